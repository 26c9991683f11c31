// Off-screen GL targets of the renderer: a multisampled colour+depth framebuffer (anti-aliasing) and a depth-only
// shadow map. Both need a current context with glad loaded; both are resized on demand and free their objects.
#pragma once
#include <glad/gl.h>

namespace pinch::render {

/// Framebuffer objects of one size; `samples` 0 means single-sampled render buffers.
class ColourDepthTarget {
 public:
  ~ColourDepthTarget() { release(); }
  /// (Re)creates the buffers if the size or sample count changed, and says so; throws std::runtime_error if the
  /// framebuffer is incomplete.
  bool ensure(int width, int height, int samples, const char* context_name);
  GLuint framebuffer() const { return fbo_; }
  void release();

 private:
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0, samples_ = -1;
};

/// A square depth texture that the shadow pass draws into and the mesh shader compares against.
class ShadowMap {
 public:
  ~ShadowMap() { release(); }
  void ensure(int size, const char* context_name);
  GLuint framebuffer() const { return fbo_; }
  GLuint texture() const { return texture_; }
  int size() const { return size_; }
  void release();

 private:
  GLuint fbo_ = 0, texture_ = 0;
  int size_ = 0;
};

/// The most samples worth asking for (4), or fewer if the implementation offers fewer; 0 without multisampling.
int multisample_count();

}  // namespace pinch::render
