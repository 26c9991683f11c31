// GLFW window context (OpenGL 3.3 core). GLFW opens libGL itself (dlopen, local symbols), so linking OSMesa
// beside it cannot make the gl* symbols clash: every entry point is loaded through glfwGetProcAddress.
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>

#include "pinch/render/gl_context.h"

#if defined(PINCH_ADDRESS_SANITIZED)
#include <atomic>
#endif

namespace pinch::render {
namespace {

// A process that opened libGL's driver through GLFW is not leak-checked at exit: the driver keeps allocations for
// the process's life in a library that is unloaded before exit, where LeakSanitizer cannot name (or suppress) it.
// Address and UB checks stay on.
#if defined(PINCH_ADDRESS_SANITIZED)
std::atomic<bool> opened_gl_driver{false};
#endif

std::string glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}

class GlfwContext final : public GlContext {
 public:
  GlfwContext(int w, int h, const std::string& title, bool visible) {
#if defined(PINCH_ADDRESS_SANITIZED)
    opened_gl_driver = true;
#endif
    if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (" + glfw_error() + "); is DISPLAY set?");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
    if (!window_) {
      const std::string why = glfw_error();
      glfwTerminate();
      throw std::runtime_error("GLFW: no OpenGL 3.3 core window (" + why + ")");
    }
    make_current();
  }
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  void make_current() override { glfwMakeContextCurrent(window_); }
  int width() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
  }
  int height() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
  }
  ProcAddress proc_address() const override { return [](const char* n) { return reinterpret_cast<void*>(glfwGetProcAddress(n)); }; }
  const char* name() const override { return "glfw"; }
  void* native() const override { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> make_glfw_context(int width, int height, const std::string& title, bool visible) {
  return std::make_unique<GlfwContext>(width, height, title, visible);
}

}  // namespace pinch::render

#if defined(PINCH_ADDRESS_SANITIZED)
extern "C" int __lsan_is_turned_off() { return pinch::render::opened_gl_driver.load() ? 1 : 0; }
#endif
