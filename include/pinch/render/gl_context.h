// One interface over the GL contexts Pinch renders into: OSMesa off-screen, a GLFW window; EGL could stand behind it.
#pragma once
#include <memory>
#include <string>

namespace pinch::render {

/// A current OpenGL 3.3 core context with a default framebuffer of width × height pixels. GL entry points are
/// loaded through proc_address() (glad), so no binary calls gl* symbols of libGL or libOSMesa directly.
class GlContext {
 public:
  using ProcAddress = void* (*)(const char*);
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual ProcAddress proc_address() const = 0;
  virtual const char* name() const = 0;
  /// The window behind the context (GLFWwindow*), or nullptr off-screen.
  virtual void* native() const { return nullptr; }
};

/// Off-screen core 3.3 context through OSMesaCreateContextAttribs (Mesa's llvmpipe). Throws std::runtime_error.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);

/// A GLFW window with a core 3.3 context (needs a display: X11, or Xvfb in tests). Throws std::runtime_error.
std::unique_ptr<GlContext> make_glfw_context(int width, int height, const std::string& title, bool visible = true);

}  // namespace pinch::render
