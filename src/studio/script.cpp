// The studio script's command table: each command a line over the studio's public operations (script.h).
#include "script.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands.h"
#include "pinch/core/param_table.h"
#include "pinch/io/json_files.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/image.h"
#include "studio_app.h"

namespace pinch::studio {

namespace {

/// One running script: the app, its frame size, and the line's error, if any.
struct Script {
  StudioApp& app;
  int w, h;
  std::string error;
  void frame() { headless_frame(app, w, h); }
  bool fail(const std::string& why) { return error = why, false; }
  bool ok_unless_error() { return app.session.status.failed() ? fail(app.session.status.text) : true; }
  void click(double x, double y, int button) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(float(x), float(y));
    frame();
    io.MouseDown[button] = true;
    frame();
    io.MouseDown[button] = false;
    frame();
  }
  /// A world point's pixel: ImGui floors the mouse position, so half a pixel more makes that the nearest pixel.
  Eigen::Vector2d pixel(const Eigen::Vector3d& p) const { return app.viewport.project(p) + Eigen::Vector2d(0.5, 0.5); }
};

using Args = std::istringstream;
struct ScriptCommand {
  const char* name;
  const char* usage;
  bool (*run)(Script&, Args&);
};

std::string word(Args& a) {
  std::string s;
  a >> s;
  return s;
}

const ScriptCommand kScriptCommands[] = {
    {"open", "PART [UNITS]", [](Script& s, Args& a) {
       const std::string p = word(a), units = word(a);
       return s.app.session.open_part(p, units.empty() ? "auto" : units) || s.fail(s.app.session.status.text);
     }},
    {"skeleton", "FILE", [](Script& s, Args& a) { return s.app.session.open_skeleton(word(a)) || s.fail(s.app.session.status.text); }},
    {"gripper", "FILE|box", [](Script& s, Args& a) {
       const std::string file = word(a);
       if (file == "box") return s.app.session.use_box_gripper(), true;
       return s.app.session.open_gripper(file) || s.fail(s.app.session.status.text);
     }},
    {"save-skeleton", "FILE", [](Script& s, Args& a) { return s.app.session.save_skeleton(word(a)) || s.fail(s.app.session.status.text); }},
    {"view", "iso|top|front|camera", [](Script& s, Args& a) {
       const auto v = render::parse_view_direction(word(a));
       if (!v) return s.fail("view: " + render::expected_view_directions());
       s.app.set_view(*v);
       return true;
     }},
    {"click", "X Y (pixels)", [](Script& s, Args& a) {
       double x, y;
       if (!(a >> x >> y)) return s.fail("expected x y (pixels)");
       s.click(x, y, 0);
       return true;
     }},
    {"click-world", "X Y Z (mm)", [](Script& s, Args& a) {
       Eigen::Vector3d p;
       if (!(a >> p.x() >> p.y() >> p.z())) return s.fail("expected x y z (mm)");
       const Eigen::Vector2d px = s.pixel(p);
       s.click(px.x(), px.y(), 0);
       return true;
     }},
    {"orbit", "DX DY (pixels)", [](Script& s, Args& a) {
       double x, y;
       if (!(a >> x >> y)) return s.fail("expected dx dy (pixels)");
       s.app.viewport.camera.orbit(x, y);
       return true;
     }},
    {"drag-world", "X0 Y0 Z0 X1 Y1 Z1 (mm)", [](Script& s, Args& a) {
       // shift + left-drag from one world point's pixel to another's, in 8 steps
       Eigen::Vector3d p0, p1;
       if (!(a >> p0.x() >> p0.y() >> p0.z() >> p1.x() >> p1.y() >> p1.z())) return s.fail("expected x0 y0 z0 x1 y1 z1 (mm)");
       ImGuiIO& io = ImGui::GetIO();
       const Eigen::Vector2d pa = s.pixel(p0), pb = s.pixel(p1);
       io.KeyShift = true;
       io.MousePos = ImVec2(float(pa.x()), float(pa.y()));
       s.frame();
       io.MouseDown[0] = true;
       for (int k = 0; k <= 8; ++k) {
         const Eigen::Vector2d p = pa + (pb - pa) * (k / 8.0);
         io.MousePos = ImVec2(float(p.x()), float(p.y()));
         s.frame();
       }
       io.MouseDown[0] = false;
       s.frame();
       io.KeyShift = false;
       return true;
     }},
    {"key", "KEY [ctrl] (a letter or digit, esc, del)", [](Script& s, Args& a) {
       const std::string k = word(a), mod = word(a);
       const int code = k == "esc" ? ImGui::GetKeyIndex(ImGuiKey_Escape)
                        : k == "del" ? ImGui::GetKeyIndex(ImGuiKey_Delete)
                                     : (k.size() == 1 ? std::toupper(k[0]) : -1);
       if (code < 0) return s.fail("unknown key " + k);
       ImGuiIO& io = ImGui::GetIO();
       io.KeyCtrl = mod == "ctrl";
       io.KeysDown[code] = true;  // held for a frame, as a person does
       s.frame();
       io.KeysDown[code] = false;
       s.frame();
       io.KeyCtrl = false;
       return true;
     }},
    {"run", "COMMAND (a menu command: undo, redo, fit, ...)", [](Script& s, Args& a) {
       const std::string id = word(a);
       const Command* c = find_command(id);
       if (!c) return s.fail("unknown menu command " + id);
       if (!c->enabled(s.app)) return s.fail(id + " is not available now");
       c->run(s.app);
       return true;
     }},
    {"set", "PARAMETER VALUE (a row of the parameter table)", [](Script& s, Args& a) {
       const std::string name = word(a);
       double v = 0;
       if (!(a >> v)) return s.fail("expected a name and a number");
       const core::RealParam* r = core::find_real_param(name);
       if (!r) return s.fail("unknown parameter " + name);
       if (const auto why = core::why_not(*r, v, false)) return s.fail(name + ": " + *why);
       s.app.session.doc.edit([&] { s.app.session.doc.params.*r->field = v; });
       return true;
     }},
    {"filter", "all|feasible|stable|robust|top", [](Script& s, Args& a) {
       const auto f = render::parse_glyph_filter(word(a));
       if (!f) return s.fail("filter: " + render::expected_glyph_filters());
       s.app.session.scene.filter = *f;
       s.app.session.touch();
       return true;
     }},
    {"generate", "", [](Script& s, Args&) {
       s.app.session.generate();
       s.frame();
       s.app.session.wait_for_generation();
       return s.ok_unless_error();
     }},
    {"wait", "(for the jobs a key or button started)", [](Script& s, Args&) {
       s.app.session.wait_for_suggestion();
       s.app.session.wait_for_generation();
       s.app.session.wait_for_pile();
       s.app.session.wait_for_pick();
       s.frame();
       return true;
     }},
    {"suggest", "", [](Script& s, Args&) {
       s.app.session.suggest_skeleton();
       s.app.session.wait_for_suggestion();
       return s.ok_unless_error();
     }},
    {"mode", "inspect|skeleton", [](Script& s, Args& a) {
       const std::string m = word(a);
       if (m == "inspect") s.app.mode = StudioApp::Mode::kInspect;
       else if (m == "skeleton") s.app.mode = StudioApp::Mode::kSkeleton;
       else return s.fail("expected inspect or skeleton");
       return true;
     }},
    {"inspect-best", "", [](Script& s, Args&) { return s.app.session.inspect_best(), true; }},
    {"add-nominal", "", [](Script& s, Args&) { return s.app.session.add_nominal() || s.fail(s.app.session.status.text); }},
    {"save-nominal", "FILE", [](Script& s, Args& a) { return s.app.session.save_nominal(word(a)) || s.fail(s.app.session.status.text); }},
    {"pile", "[SEED]", [](Script& s, Args& a) {
       unsigned seed = 1;
       a >> seed;
       s.app.session.make_pile(seed);
       s.app.session.wait_for_pile();
       return s.ok_unless_error();
     }},
    {"pick", "[bullet|mujoco] (the pile's best option, in Bullet unless told; then played from its start)", [](Script& s, Args& a) {
       std::string engine = "bullet";
       a >> engine;
       if (engine != "bullet" && engine != "mujoco") return s.fail("expected bullet or mujoco");
       s.app.session.pick_engine = engine == "mujoco" ? bin_picking::PickEngine::kMujoco : bin_picking::PickEngine::kBullet;
       s.app.session.pick_best();
       s.app.session.wait_for_pick();
       return s.ok_unless_error();
     }},
    {"sense", "CAMERA.json [none|dexnet|nguyen|dropout] [estimates|cloud|truth] (the pile seen by a depth camera)", [](Script& s, Args& a) {
       const std::string camera = word(a);
       std::string noise = "none", show = "estimates";
       a >> noise >> show;
       try {
         s.app.inspector.noise = static_cast<int>(sensing::noise_model(noise));
       } catch (const std::invalid_argument& e) {
         return s.fail(e.what());
       }
       if (show != "estimates" && show != "cloud" && show != "truth") return s.fail("expected estimates, cloud or truth");
       s.app.session.sensed_show = show == "cloud" ? SensedShow::kCloud : show == "truth" ? SensedShow::kTruth : SensedShow::kEstimates;
       // the panel's fields show what the script chose, as if typed there
       std::snprintf(s.app.inspector.camera_path, sizeof s.app.inspector.camera_path, "%s", camera.c_str());
       s.app.session.sense_pile(camera, static_cast<sensing::NoiseModel>(s.app.inspector.noise));
       s.app.session.wait_for_sensing();
       s.app.session.touch();
       return s.ok_unless_error();
     }},
    {"pick-time", "SECONDS (the pick's clock: the frame shown, playing stopped)", [](Script& s, Args& a) {
       double t = 0.0;
       if (!(a >> t) || !std::isfinite(t)) return s.fail("expected a time in seconds");
       s.app.session.pick_playing = false;
       s.app.session.show_pick_at(t);
       s.app.session.touch();
       return true;
     }},
    {"plan-for-hold", "on|off (the next pile's options rated as pinch clear --plan-for-hold rates them)", [](Script& s, Args& a) {
       const std::string on = word(a);
       if (on != "on" && on != "off") return s.fail("expected on or off");
       s.app.session.plan_for_hold = on == "on";
       return true;
     }},
    {"show-pile", "on|off", [](Script& s, Args& a) {
       s.app.session.show_pile = word(a) != "off";
       s.app.session.touch();
       return true;
     }},
    {"open-recent", "K", [](Script& s, Args& a) {
       std::size_t k = 0;
       a >> k;
       if (k >= s.app.session.recent.size()) return s.fail("no recent part " + std::to_string(k));
       return s.app.session.open_part(s.app.session.recent[k]) || s.fail(s.app.session.status.text);
     }},
    {"save-session", "FILE", [](Script& s, Args& a) { return s.app.session.save_session(word(a)) || s.fail(s.app.session.status.text); }},
    {"load-session", "FILE", [](Script& s, Args& a) { return s.app.session.load_session(word(a)) || s.fail(s.app.session.status.text); }},
    {"kill", "(as a user's kill -9: tests check that the autosave survives it)", [](Script&, Args&) {
       std::fflush(stdout);
       std::raise(SIGKILL);
       return true;
     }},
    {"frames", "[N]", [](Script& s, Args& a) {
       int n = 1;
       a >> n;
       for (int k = 0; k < n; ++k) s.frame();
       return true;
     }},
    {"screenshot", "FILE.png", [](Script& s, Args& a) {
       const std::string p = word(a);
       s.frame();
       s.frame();
       render::write_png(p, s.app.viewport.screenshot());
       std::printf("screenshot  %s\n", p.c_str());
       return true;
     }},
};

void map_keys(ImGuiIO& io) {
  // the key codes GLFW's backend would map, so scripts press the same keys as a user
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  for (auto [key, code] : {std::pair{ImGuiKey_A, 'A'}, {ImGuiKey_C, 'C'}, {ImGuiKey_V, 'V'}, {ImGuiKey_X, 'X'},
                           {ImGuiKey_Y, 'Y'}, {ImGuiKey_Z, 'Z'}})
    io.KeyMap[key] = code;
}

}  // namespace

int run_script(const std::string& path, int w, int h, const core::GripperSpec& gripper) {
  std::ifstream in(path);
  if (!in) return std::fprintf(stderr, "pinch-studio: error: %s: cannot open the script\n", path.c_str()), 2;
  auto ctx = render::make_osmesa_context(w, h);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini: the same script, the same layout
  ImGui::StyleColorsLight();
  StudioApp app(*ctx, w, h);
  app.session.doc.gripper = gripper;
  ImGui_ImplOpenGL3_Init("#version 330 core");
  map_keys(ImGui::GetIO());
  Script script{app, w, h, {}};
  script.frame();
  std::string line, shown;
  int number = 0, status = 0;
  while (status == 0 && std::getline(in, line)) {
    if (app.session.status.text != shown) std::printf("status      %s\n", (shown = app.session.status.text).c_str());
    ++number;
    Args args(line);
    std::string name;
    if (!(args >> name) || name[0] == '#') continue;
    const ScriptCommand* command = nullptr;
    for (const ScriptCommand& c : kScriptCommands)
      if (name == c.name) command = &c;
    if (!command) script.error = "unknown command " + name;
    else command->run(script, args);
    if (!script.error.empty()) {
      std::fprintf(stderr, "pinch-studio: error: %s: line %d: %s\n", path.c_str(), number, script.error.c_str());
      status = 2;
    }
  }
  if (app.session.status.text != shown) std::printf("status      %s\n", app.session.status.text.c_str());
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return status;
}

}  // namespace pinch::studio
