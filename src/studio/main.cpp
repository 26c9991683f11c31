// pinch-studio: the interactive authoring tool in a GLFW window, or headless under OSMesa driven by a script.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "pinch/describe/gripper_file.h"
#include "pinch/io/json_files.h"
#include "pinch/render/gl_context.h"
#include "script.h"
#include "studio_app.h"

using namespace pinch;

namespace {

int run_window(const std::string& part, const std::string& units, const std::string& skeleton, int w, int h, int frames,
               const core::GripperSpec& gripper) {
  auto ctx = render::make_glfw_context(w, h, "pinch-studio");
  auto* window = static_cast<GLFWwindow*>(ctx->native());
  ImGui::CreateContext();
  ImGui::StyleColorsLight();
  studio::StudioApp app(*ctx, ctx->width(), ctx->height());
  app.session.doc.gripper = gripper;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  glfwSetWindowUserPointer(window, &app);
  glfwSetDropCallback(window, [](GLFWwindow* win, int n, const char** paths) {
    if (n > 0) static_cast<studio::StudioApp*>(glfwGetWindowUserPointer(win))->session.open_part(paths[0]);
  });
  if (!part.empty()) app.session.open_part(part, units);
  if (!skeleton.empty()) app.session.open_skeleton(skeleton);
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
  std::printf("status      %s\n", app.session.status.text.c_str());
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
    const core::GripperSpec gripper = gripper_file.empty() ? core::GripperSpec{} : describe::read_gripper_file(gripper_file);
    return script.empty() ? run_window(part, units, skeleton, w, h, frames, gripper) : studio::run_script(script, w, h, gripper);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pinch-studio: error: %s\n", e.what());
    return 1;
  }
}
