// pinch-studio: a Session, the Viewport that draws it and the panels over them, one ImGui frame at a time, the same
// in a window and headless. The viewport's mouse (nodes, inspection, the camera) and quitting are the app's own.
#pragma once
#include <string>

#include "panels.h"
#include "pinch/render/gl_context.h"
#include "session.h"
#include "viewport.h"

namespace pinch::studio {

class StudioApp {
 public:
  StudioApp(render::GlContext& context, int width, int height);
  Session session;
  Viewport viewport;
  MenuBar menu;
  FileBrowser browser;
  ParametersPanel parameters;
  SkeletonPanel skeleton;
  InspectorPanel inspector;
  StatusLine status_line;

  /// What a left click in the viewport does.
  enum class Mode { kSkeleton, kInspect };
  Mode mode = Mode::kSkeleton;
  /// Draws one frame: jobs collected, the UI, then the scene (ImGui::NewFrame must have been called by the host).
  void frame();
  void resize(int width, int height) { viewport.resize(width, height); }
  /// A standard view direction, or kCamera: the current one; either way fitted to the part.
  void set_view(render::ViewDirection view);
  /// A click in the viewport (pixels from the top left): places a node, or picks an existing one; in inspect mode,
  /// inspects the glyph under it.
  void click_viewport(double x, double y);
  /// Inspect mode: the shown glyph nearest the click (within 10 px), or nothing.
  void inspect_at(double x, double y);
  bool quit = false;
  /// Set when the window asks to close: quits at once if nothing is unsaved, else asks.
  void request_quit();

 private:
  void handle_mouse();
  void quit_prompt();
  bool quit_prompt_ = false;
  int drag_node_ = -1;
  bool drag_started_ = false;
};

/// One headless frame at w x h: ImGui input as the caller left it in ImGui::GetIO(), then the UI and the scene drawn
/// into the current (OSMesa) framebuffer through the OpenGL 3 backend. The script runner and the benchmarks use it.
void headless_frame(StudioApp& app, int w, int h);

}  // namespace pinch::studio
