// One interface over the GL contexts Pinch renders into: OSMesa off-screen now, a GLFW window or EGL behind it later.
#pragma once
#include <memory>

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
};

/// Off-screen core 3.3 context through OSMesaCreateContextAttribs (Mesa's llvmpipe). Throws std::runtime_error.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);

}  // namespace pinch::render
