// OSMesa off-screen GL 3.3 core context, Mesa's library opened on first use. Kept apart from glad: osmesa.h pulls in
// the system GL headers.
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "pinch/core/backend.h"
#include "pinch/render/gl_context.h"

namespace pinch::render {
namespace {

// the four entry points used, from the library Debian's libosmesa6 installs
struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs;
  decltype(&::OSMesaDestroyContext) destroy_context;
  decltype(&::OSMesaMakeCurrent) make_current;
  decltype(&::OSMesaGetProcAddress) get_proc_address;
};
const OsMesa& osmesa() {
  static const OsMesa api = [] {
    const auto get = [](const char* s) { return core::system_symbol("libOSMesa.so.8", s); };
    return OsMesa{reinterpret_cast<decltype(&::OSMesaCreateContextAttribs)>(get("OSMesaCreateContextAttribs")),
                  reinterpret_cast<decltype(&::OSMesaDestroyContext)>(get("OSMesaDestroyContext")),
                  reinterpret_cast<decltype(&::OSMesaMakeCurrent)>(get("OSMesaMakeCurrent")),
                  reinterpret_cast<decltype(&::OSMesaGetProcAddress)>(get("OSMesaGetProcAddress"))};
  }();
  return api;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int w, int h) : w_(w), h_(h), buffer_(static_cast<std::size_t>(w) * h * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = osmesa().create_context_attribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: no OpenGL 3.3 core context (is Mesa's libosmesa6 installed?)");
    make_current();
  }
  ~OsMesaContext() override { osmesa().destroy_context(ctx_); }
  void make_current() override {
    if (!osmesa().make_current(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
      throw std::runtime_error("OSMesa: cannot make the " + std::to_string(w_) + "x" + std::to_string(h_) + " context current");
  }
  int width() const override { return w_; }
  int height() const override { return h_; }
  ProcAddress proc_address() const override { return [](const char* n) { return reinterpret_cast<void*>(osmesa().get_proc_address(n)); }; }
  const char* name() const override { return "osmesa"; }

 private:
  int w_, h_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("--size: expected 1 to 8192 pixels each way, got " + std::to_string(width) + "x" + std::to_string(height));
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace pinch::render
