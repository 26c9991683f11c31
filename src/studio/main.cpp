// pinch-studio: the interactive authoring tool in a GLFW window, or headless under OSMesa driven by a script.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "pinch/io/json_files.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/image.h"
#include "studio_app.h"

using namespace pinch;

namespace {

// Runs the script's commands; returns the exit status. Each failing line is reported with its number.
int run_script(const std::string& path, int w, int h, const core::GripperSpec& gripper) {
  std::ifstream in(path);
  if (!in) return std::fprintf(stderr, "pinch-studio: error: %s: cannot open the script\n", path.c_str()), 2;
  auto ctx = render::make_osmesa_context(w, h);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini: the same script, the same layout
  ImGui::StyleColorsLight();
  studio::StudioApp app(*ctx, w, h);
  app.gripper = gripper;
  ImGui_ImplOpenGL3_Init("#version 330 core");
  ImGuiIO& io = ImGui::GetIO();
  // the key codes GLFW's backend would map, so scripts press the same keys as a user
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  for (auto [key, code] : {std::pair{ImGuiKey_A, 'A'}, {ImGuiKey_C, 'C'}, {ImGuiKey_V, 'V'}, {ImGuiKey_X, 'X'},
                           {ImGuiKey_Y, 'Y'}, {ImGuiKey_Z, 'Z'}})
    io.KeyMap[key] = code;
  studio::headless_frame(app, w, h);
  std::string line;
  int number = 0, status = 0;
  auto click = [&](double x, double y, int button) {
    io.MousePos = ImVec2(float(x), float(y));
    studio::headless_frame(app, w, h);
    io.MouseDown[button] = true;
    studio::headless_frame(app, w, h);
    io.MouseDown[button] = false;
    studio::headless_frame(app, w, h);
  };
  std::string shown;
  while (status == 0 && std::getline(in, line)) {
    if (app.status != shown) std::printf("status      %s\n", (shown = app.status).c_str());
    ++number;
    std::istringstream ss(line);
    std::string cmd;
    if (!(ss >> cmd) || cmd[0] == '#') continue;
    auto fail = [&](const std::string& why) {
      std::fprintf(stderr, "pinch-studio: error: %s: line %d: %s\n", path.c_str(), number, why.c_str());
      status = 2;
    };
    if (cmd == "open") {
      std::string p, units = "auto";
      ss >> p >> units;
      if (!app.open_part(p, units)) fail(app.status);
    } else if (cmd == "skeleton") {
      std::string p;
      ss >> p;
      if (!app.open_skeleton(p)) fail(app.status);
    } else if (cmd == "gripper") {
      std::string p;
      ss >> p;
      try {
        app.gripper = io::read_gripper(p);
      } catch (const std::exception& e) {
        fail(e.what());
      }
    } else if (cmd == "save-skeleton") {
      std::string p;
      ss >> p;
      if (!app.save_skeleton(p)) fail(app.status);
    } else if (cmd == "view") {
      std::string v;
      ss >> v;
      app.set_view(v.c_str());
    } else if (cmd == "click" || cmd == "click-world" || cmd == "orbit") {
      double x = 0, y = 0, z = 0;
      if (cmd == "click-world") {
        if (!(ss >> x >> y >> z)) { fail("expected x y z (mm)"); continue; }
        // ImGui floors the mouse position: half a pixel more makes that the nearest pixel, not the one up and left
        const Eigen::Vector2d p = app.project({x, y, z}) + Eigen::Vector2d(0.5, 0.5);
        click(p.x(), p.y(), 0);
      } else if (cmd == "click") {
        if (!(ss >> x >> y)) { fail("expected x y (pixels)"); continue; }
        click(x, y, 0);
      } else {
        if (!(ss >> x >> y)) { fail("expected dx dy (pixels)"); continue; }
        app.camera.orbit(x, y);
      }
    } else if (cmd == "drag-world") {
      // shift + left-drag from one world point's pixel to another's, in 8 steps
      Eigen::Vector3d a, b;
      if (!(ss >> a.x() >> a.y() >> a.z() >> b.x() >> b.y() >> b.z())) { fail("expected x0 y0 z0 x1 y1 z1 (mm)"); continue; }
      const Eigen::Vector2d half(0.5, 0.5);  // as for click-world
      const Eigen::Vector2d pa = app.project(a) + half, pb = app.project(b) + half;
      io.KeyShift = true;
      io.MousePos = ImVec2(float(pa.x()), float(pa.y()));
      studio::headless_frame(app, w, h);
      io.MouseDown[0] = true;
      for (int k = 0; k <= 8; ++k) {
        const Eigen::Vector2d p = pa + (pb - pa) * (k / 8.0);
        io.MousePos = ImVec2(float(p.x()), float(p.y()));
        studio::headless_frame(app, w, h);
      }
      io.MouseDown[0] = false;
      studio::headless_frame(app, w, h);
      io.KeyShift = false;
    } else if (cmd == "key") {
      std::string k, mod;
      ss >> k >> mod;
      const int code = k == "esc" ? ImGui::GetKeyIndex(ImGuiKey_Escape)
                       : k == "del" ? ImGui::GetKeyIndex(ImGuiKey_Delete)
                                    : (k.size() == 1 ? std::toupper(k[0]) : -1);
      if (code < 0) { fail("unknown key " + k); continue; }
      io.KeyCtrl = mod == "ctrl";
      io.KeysDown[code] = true;
      studio::headless_frame(app, w, h);
      io.KeysDown[code] = false;
      studio::headless_frame(app, w, h);
      io.KeyCtrl = false;
    } else if (cmd == "set") {
      std::string name;
      double v = 0;
      if (!(ss >> name >> v)) { fail("expected a name and a number"); continue; }
      if (name == "delta_d") app.params.delta_d = v;
      else if (name == "epsilon") app.params.epsilon = v;
      else if (name == "alpha") app.params.alpha = v;
      else if (name == "mu") app.params.mu = v;
      else fail("unknown parameter " + name);
    } else if (cmd == "filter") {
      std::string f;
      ss >> f;
      const auto filter = render::parse_glyph_filter(f);
      if (!filter) fail("filter: " + render::expected_glyph_filters());
      else app.scene.filter = *filter;
      app.touch();
    } else if (cmd == "generate") {
      app.generate();
      studio::headless_frame(app, w, h);
      app.wait_for_generation();
      if (app.status.rfind("error", 0) == 0) fail(app.status);
    } else if (cmd == "wait") {  // for the background jobs a key or button started: suggestion, generation, pile
      app.wait_for_suggestion();
      app.wait_for_generation();
      app.wait_for_pile();
      studio::headless_frame(app, w, h);
    } else if (cmd == "suggest") {
      app.suggest_skeleton();
      app.wait_for_suggestion();
      if (app.status.rfind("error", 0) == 0) fail(app.status);
    } else if (cmd == "mode") {
      std::string m;
      ss >> m;
      if (m == "inspect") app.mode = studio::StudioApp::Mode::kInspect;
      else if (m == "skeleton") app.mode = studio::StudioApp::Mode::kSkeleton;
      else fail("expected inspect or skeleton");
    } else if (cmd == "inspect-best") {
      app.inspect_best();
    } else if (cmd == "add-nominal") {
      if (!app.add_nominal()) fail(app.status);
    } else if (cmd == "save-nominal") {
      std::string p;
      ss >> p;
      if (!app.save_nominal(p)) fail(app.status);
    } else if (cmd == "pile") {
      unsigned seed = 1;
      ss >> seed;
      app.make_pile(seed);
      app.wait_for_pile();
      if (app.status.rfind("error", 0) == 0) fail(app.status);
    } else if (cmd == "show-pile") {
      std::string v;
      ss >> v;
      app.show_pile = v != "off";
      app.touch();
    } else if (cmd == "open-recent") {
      std::size_t k = 0;
      ss >> k;
      if (k >= app.recent.size()) fail("no recent part " + std::to_string(k));
      else if (!app.open_part(app.recent[k])) fail(app.status);
    } else if (cmd == "save-session" || cmd == "load-session") {
      std::string p;
      ss >> p;
      if (!(cmd == "save-session" ? app.save_session(p) : app.load_session(p))) fail(app.status);
    } else if (cmd == "kill") {
      std::fflush(stdout);
      std::raise(SIGKILL);  // as a user's kill -9: tests check that the autosave survives it
    } else if (cmd == "frames") {
      int n = 1;
      ss >> n;
      for (int k = 0; k < n; ++k) studio::headless_frame(app, w, h);
    } else if (cmd == "screenshot") {
      std::string p;
      ss >> p;
      studio::headless_frame(app, w, h);
      studio::headless_frame(app, w, h);
      render::write_png(p, app.screenshot());
      std::printf("screenshot  %s\n", p.c_str());
    } else {
      fail("unknown command " + cmd);
    }
  }
  if (app.status != shown) std::printf("status      %s\n", app.status.c_str());
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return status;
}

int run_window(const std::string& part, const std::string& units, const std::string& skeleton, int w, int h, int frames,
               const core::GripperSpec& gripper) {
  auto ctx = render::make_glfw_context(w, h, "pinch-studio");
  auto* window = static_cast<GLFWwindow*>(ctx->native());
  ImGui::CreateContext();
  ImGui::StyleColorsLight();
  studio::StudioApp app(*ctx, ctx->width(), ctx->height());
  app.gripper = gripper;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  glfwSetWindowUserPointer(window, &app);
  glfwSetDropCallback(window, [](GLFWwindow* win, int n, const char** paths) {
    if (n > 0) static_cast<studio::StudioApp*>(glfwGetWindowUserPointer(win))->open_part(paths[0]);
  });
  if (!part.empty()) app.open_part(part, units);
  if (!skeleton.empty()) app.open_skeleton(skeleton);
  glfwSwapInterval(1);
  for (int f = 0; !app.quit && (frames <= 0 || f < frames); ++f) {
    glfwPollEvents();
    if (glfwWindowShouldClose(window)) {  // the window's close button asks about unsaved changes first
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      app.request_quit();
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    app.resize(fw, fh);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window);
  }
  std::printf("status      %s\n", app.status.c_str());
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"pinch-studio: draw a part's skeleton, generate and inspect its grasps"};
  std::string part, units = "auto", skeleton, script, size = "1280x720", gripper_file;
  int frames = 0;
  cli.add_option("part", part, "part mesh to open");
  cli.add_option("--units", units, "units of the part file")->capture_default_str();
  cli.add_option("--skeleton,-s", skeleton, "skeleton JSON to open");
  cli.add_option("--gripper,-g", gripper_file, "gripper JSON (default: the built-in 50 mm parallel jaw)");
  cli.add_option("--script", script, "run headless under OSMesa: a file of commands (see README)");
  cli.add_option("--size", size, "WIDTHxHEIGHT")->capture_default_str();
  cli.add_option("--frames", frames, "quit after this many frames (smoke tests)");
  CLI11_PARSE(cli, argc, argv);
  int w = 0, h = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
    return std::fprintf(stderr, "pinch-studio: error: --size: expected WIDTHxHEIGHT, 64 to 8192 each\n"), 2;
  try {
    const core::GripperSpec gripper = gripper_file.empty() ? core::GripperSpec{} : io::read_gripper(gripper_file);
    return script.empty() ? run_window(part, units, skeleton, w, h, frames, gripper) : run_script(script, w, h, gripper);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinch-studio: error: %s\n", e.what());
    return 1;
  }
}
