// The OpenGL 3.3 core renderer: three programs (instanced meshes, lines, overlay) and one draw per batch.
#include "pinch/render/renderer.h"

#include <glad/gl.h>

#include <stdexcept>
#include <string>

namespace pinch::render {

const char* shader_source(const char* name);  // generated from shaders/ at build time

namespace {

GLuint compile(GLenum type, const char* file) {
  const char* src = shader_source(file);
  if (!src) throw std::runtime_error(std::string("shader ") + file + " is not built in");
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shaders/") + file + ": " + log);
  }
  return s;
}

GLuint program(const char* vert, const char* frag) {
  const GLuint p = glCreateProgram(), v = compile(GL_VERTEX_SHADER, vert), f = compile(GL_FRAGMENT_SHADER, frag);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shaders ") + vert + " + " + frag + ": " + log);
  }
  return p;
}

template <class T>
void upload(GLuint buffer, const std::vector<T>& data) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(T), data.data(), GL_STREAM_DRAW);
}

Eigen::Matrix4d view_projection(const DrawList& list, int w, int h) {
  const double dist = (list.camera.eye - list.camera.target).norm();
  return list.camera.projection(double(w) / h, dist / 100.0, dist * 20.0) * list.camera.view();
}

// glad's entry points are process-wide: reload them whenever a renderer on another kind of context draws (OSMesa's
// and GLX's functions are different), so one process can use both, as the studio's tests do
void load_gl(GlContext& context) {
  static GlContext::ProcAddress loaded = nullptr;
  context.make_current();
  if (loaded == context.proc_address()) return;
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(context.proc_address())))
    throw std::runtime_error(std::string(context.name()) + ": cannot load OpenGL entry points");
  loaded = context.proc_address();
}

}  // namespace

struct Renderer::Gl {
  GLuint mesh = 0, line = 0, overlay = 0, vao = 0, buffers[4] = {};
  GLuint kept = 0, kept_colour = 0, kept_depth = 0;  ///< draw_kept's framebuffer and its render buffers
  int kept_width = 0, kept_height = 0;
  bool kept_drawn = false;
};

Renderer::Renderer(GlContext& context) : gl_(std::make_unique<Gl>()), context_(context) {
  load_gl(context_);
  if (!GLAD_GL_VERSION_3_3) throw std::runtime_error(std::string(context_.name()) + ": OpenGL 3.3 core is not available");
  gl_->mesh = program("mesh.vert", "mesh.frag");
  gl_->line = program("line.vert", "flat.frag");
  gl_->overlay = program("overlay.vert", "flat.frag");
  glGenVertexArrays(1, &gl_->vao);
  glGenBuffers(4, gl_->buffers);
}

Renderer::~Renderer() {
  load_gl(context_);
  if (gl_->kept) {
    glDeleteFramebuffers(1, &gl_->kept);
    glDeleteRenderbuffers(1, &gl_->kept_colour);
    glDeleteRenderbuffers(1, &gl_->kept_depth);
  }
  glDeleteBuffers(4, gl_->buffers);
  glDeleteVertexArrays(1, &gl_->vao);
  glDeleteProgram(gl_->mesh);
  glDeleteProgram(gl_->line);
  glDeleteProgram(gl_->overlay);
}

Eigen::Vector2d Renderer::project(const DrawList& list, const Eigen::Vector3d& world, int w, int h) {
  const Eigen::Vector4d c = view_projection(list, w, h) * world.homogeneous();
  return {(c.x() / c.w() * 0.5 + 0.5) * w, (0.5 - c.y() / c.w() * 0.5) * h};
}

void Renderer::draw(const DrawList& list) {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  glViewport(0, 0, w, h);
  glClearColor(list.background.x(), list.background.y(), list.background.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(gl_->vao);
  const Eigen::Matrix4f vp = view_projection(list, w, h).cast<float>(), view = list.camera.view().cast<float>();
  GLuint* b = gl_->buffers;

  auto draw_meshes = [&](bool transparent) {
    glUseProgram(gl_->mesh);
    glUniformMatrix4fv(glGetUniformLocation(gl_->mesh, "view_projection"), 1, GL_FALSE, vp.data());
    glUniformMatrix4fv(glGetUniformLocation(gl_->mesh, "view"), 1, GL_FALSE, view.data());
    for (const auto& m : list.meshes) {
      std::vector<Eigen::Matrix4f> poses;
      std::vector<Eigen::Vector4f> colours;
      for (std::size_t i = 0; i < m.instance_poses.size(); ++i)
        if ((m.instance_colours[i].w() < 1.0f) == transparent) {
          poses.push_back(m.instance_poses[i]);
          colours.push_back(m.instance_colours[i]);
        }
      if (poses.empty() || m.positions.empty()) continue;
      upload(b[0], m.positions);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      glVertexAttribDivisor(0, 0);
      upload(b[1], m.normals);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      glVertexAttribDivisor(1, 0);
      upload(b[2], poses);
      for (int c = 0; c < 4; ++c) {
        glEnableVertexAttribArray(2 + c);
        glVertexAttribPointer(2 + c, 4, GL_FLOAT, GL_FALSE, sizeof(Eigen::Matrix4f), reinterpret_cast<void*>(c * 4 * sizeof(float)));
        glVertexAttribDivisor(2 + c, 1);
      }
      upload(b[3], colours);
      glEnableVertexAttribArray(6);
      glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
      glVertexAttribDivisor(6, 1);
      const GLsizei n = static_cast<GLsizei>(m.positions.size());
      glUniform1f(glGetUniformLocation(gl_->mesh, "edge_darkening"), 0.0f);
      if (m.wireframe_overlay) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
      }
      glDrawArraysInstanced(GL_TRIANGLES, 0, n, static_cast<GLsizei>(poses.size()));
      glDisable(GL_POLYGON_OFFSET_FILL);
      if (m.wireframe_overlay) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glUniform1f(glGetUniformLocation(gl_->mesh, "edge_darkening"), 0.45f);
        glDrawArraysInstanced(GL_TRIANGLES, 0, n, static_cast<GLsizei>(poses.size()));
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      }
      for (int a = 2; a <= 6; ++a) glVertexAttribDivisor(a, 0), glDisableVertexAttribArray(a);
    }
  };

  glDisable(GL_BLEND);  // opaque instances: blending them changes nothing and costs llvmpipe a read per fragment
  draw_meshes(false);
  glEnable(GL_BLEND);
  for (const LineBatch* lines : {&list.glyph_lines, &list.lines}) {
    if (lines->points.empty()) continue;
    glUseProgram(gl_->line);
    glUniformMatrix4fv(glGetUniformLocation(gl_->line, "view_projection"), 1, GL_FALSE, vp.data());
    upload(b[0], lines->points);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    upload(b[1], lines->colours);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines->points.size()));
  }
  glDepthMask(GL_FALSE);
  draw_meshes(true);
  glDepthMask(GL_TRUE);

  Overlay overlay = list.overlay;
  for (const auto& l : list.labels) {
    const Eigen::Vector2d p = project(list, l.at, w, h);
    overlay.rect(float(p.x() - 4), float(p.y() - 4), float(p.x() + 6 + 12 * l.text.size()), float(p.y() + 18), {1, 1, 1, 0.85f});
    overlay.text(float(p.x()), float(p.y()), l.text, l.colour, 2.0f);
  }
  if (!overlay.points.empty()) {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(gl_->overlay);
    glUniform2f(glGetUniformLocation(gl_->overlay, "viewport"), float(w), float(h));
    upload(b[0], overlay.points);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    upload(b[1], overlay.colours);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(overlay.points.size()));
    glEnable(GL_DEPTH_TEST);
  }
  // no glFinish here: the studio draws its UI after the scene, and llvmpipe then rasterises both in one go
  // (a finish in between cost a second pass over the frame and OSMesa's copy to the buffer, ~1 ms a frame);
  // read_pixels and finish wait for it, a window's buffer swap does
}

void Renderer::draw_kept(const DrawList& list, bool redraw) {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  Gl& g = *gl_;
  if (!g.kept || g.kept_width != w || g.kept_height != h) {
    if (!g.kept) {
      glGenFramebuffers(1, &g.kept);
      glGenRenderbuffers(1, &g.kept_colour);
      glGenRenderbuffers(1, &g.kept_depth);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, g.kept_colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, g.kept_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, g.kept);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.kept_colour);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.kept_depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(std::string(context_.name()) + ": cannot make an off-screen framebuffer");
    g.kept_width = w, g.kept_height = h, g.kept_drawn = false;
  }
  if (redraw || !g.kept_drawn) {
    glBindFramebuffer(GL_FRAMEBUFFER, g.kept);
    draw(list);
    g.kept_drawn = true;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.kept);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::finish() const {
  load_gl(context_);
  glFinish();
}

Image Renderer::read_pixels() const {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  std::vector<std::uint8_t> rows(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < h; ++y)  // GL's first row is the bottom one
    std::copy_n(&rows[static_cast<std::size_t>(h - 1 - y) * w * 4], w * 4, &img.rgba[static_cast<std::size_t>(y) * w * 4]);
  return img;
}

}  // namespace pinch::render
