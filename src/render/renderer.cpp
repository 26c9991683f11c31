// The OpenGL 3.3 core renderer: instanced meshes with an overhead shadow map, lines and the overlay, multisampled.
#include "pinch/render/renderer.h"

#include <glad/gl.h>

#include "gl_targets.h"

#include <stdexcept>
#include <string>

namespace pinch::render {

const char* shader_source(const char* name);  // generated from shaders/ at build time

namespace {

// a compiled shader or linked program, or its log in an exception naming `what`
template <class Query, class Log>
void check_built(GLuint object, GLenum status, Query query, Log log, const std::string& what) {
  GLint ok = 0;
  query(object, status, &ok);
  if (ok) return;
  char text[2048];
  log(object, sizeof text, nullptr, text);
  throw std::runtime_error(what + ": " + text);
}

// `defines` go right after the source's #version line
GLuint compile(GLenum type, const char* file, const std::string& defines = "") {
  const char* src = shader_source(file);
  if (!src) throw std::runtime_error(std::string("shader ") + file + " is not built in");
  const std::string text(src);
  const std::size_t eol = text.find('\n', text.find("#version"));
  const std::string full = text.substr(0, eol + 1) + defines + text.substr(eol + 1);
  const char* source = full.c_str();
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  check_built(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, std::string("shaders/") + file);
  return s;
}

GLuint program(const char* vert, const char* frag, const std::string& defines = "") {
  const GLuint p = glCreateProgram(), v = compile(GL_VERTEX_SHADER, vert, defines),
               f = compile(GL_FRAGMENT_SHADER, frag, defines);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  check_built(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, std::string("shaders ") + vert + " + " + frag);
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
  GLuint mesh = 0, shadowed = 0, line = 0, overlay = 0, depth = 0, vao = 0, buffers[4] = {};
  ColourDepthTarget kept;          ///< draw_kept's image
  ColourDepthTarget multisampled;  ///< where a full-quality frame is drawn before it is resolved
  ShadowMap shadow;
  int samples = 0;  ///< multisampling's samples a pixel, 0 where the context offers none
  bool kept_drawn = false;
};

Renderer::Renderer(GlContext& context) : gl_(std::make_unique<Gl>()), context_(context) {
  load_gl(context_);
  if (!GLAD_GL_VERSION_3_3) throw std::runtime_error(std::string(context_.name()) + ": OpenGL 3.3 core is not available");
  gl_->mesh = program("mesh.vert", "mesh.frag");
  // batches that receive shadows get their own program: the shadow lookups cost llvmpipe even where skipped
  gl_->shadowed = program("mesh.vert", "mesh.frag", "#define SHADOWS 1\n");
  gl_->depth = program("mesh.vert", "depth.frag");
  gl_->line = program("line.vert", "flat.frag");
  gl_->overlay = program("overlay.vert", "flat.frag");
  glGenVertexArrays(1, &gl_->vao);
  glGenBuffers(4, gl_->buffers);
  gl_->samples = multisample_count();
}

Renderer::~Renderer() {
  load_gl(context_);
  gl_->kept.release();
  gl_->multisampled.release();
  gl_->shadow.release();
  glDeleteBuffers(4, gl_->buffers);
  glDeleteVertexArrays(1, &gl_->vao);
  for (GLuint p : {gl_->mesh, gl_->shadowed, gl_->depth, gl_->line, gl_->overlay}) glDeleteProgram(p);
}

Eigen::Vector2d Renderer::project(const DrawList& list, const Eigen::Vector3d& world, int w, int h) {
  const Eigen::Vector4d c = view_projection(list, w, h) * world.homogeneous();
  return {(c.x() / c.w() * 0.5 + 0.5) * w, (0.5 - c.y() / c.w() * 0.5) * h};
}

namespace {

// Instances of every batch whose colour is opaque (or not) and that `wanted` admits, with `program` bound and its
// uniforms set; `per_batch` sets a batch's own uniforms.
template <class Wanted, class PerBatch>
void draw_batches(const DrawList& list, GLuint program, const GLuint* b, bool transparent, Wanted wanted, PerBatch per_batch) {
  glUseProgram(program);
  for (const auto& m : list.meshes) {
    if (!wanted(m)) continue;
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
    per_batch(m, static_cast<GLsizei>(m.positions.size()), static_cast<GLsizei>(poses.size()));
    for (int a = 2; a <= 6; ++a) glVertexAttribDivisor(a, 0), glDisableVertexAttribArray(a);
  }
}

// The overhead light's orthographic view of every caster and receiver: a box around them seen from above, a little
// from the front so that a shadow shows beside what casts it in the standard views.
Eigen::Matrix4f light_view_projection(const DrawList& list) {
  Eigen::AlignedBox3f box;
  for (const auto& m : list.meshes) {
    if (!m.casts_shadow && !m.receives_shadow) continue;
    Eigen::AlignedBox3f local;
    for (const auto& p : m.positions) local.extend(p);
    if (local.isEmpty()) continue;
    for (const auto& T : m.instance_poses)
      for (int c = 0; c < 8; ++c) box.extend((T * local.corner(Eigen::AlignedBox3f::CornerType(c)).homogeneous()).head<3>());
  }
  const Eigen::Vector3f centre = box.center();
  const float radius = std::max(1.0f, box.diagonal().norm() / 2);
  const Eigen::Vector3f to_light = Eigen::Vector3f(0.15f, -0.25f, 1.0f).normalized();
  const Eigen::Vector3f z = to_light, x = Eigen::Vector3f::UnitY().cross(z).normalized(), y = z.cross(x);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = x.transpose(), view.block<1, 3>(1, 0) = y.transpose(), view.block<1, 3>(2, 0) = z.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * (centre + to_light * 2 * radius);
  Eigen::Matrix4f ortho = Eigen::Matrix4f::Identity();  // x, y in [-radius, radius]; depth from radius to 3 radius
  ortho(0, 0) = ortho(1, 1) = 1.0f / radius;
  ortho(2, 2) = -1.0f / radius, ortho(2, 3) = -2.0f;
  return ortho * view;
}

bool has_receiver(const DrawList& list) {
  for (const auto& m : list.meshes)
    if (m.receives_shadow && !m.instance_poses.empty()) return true;
  return false;
}

}  // namespace

namespace {
// the casters' depth from the light, into the bound shadow map
void draw_shadow_casters(const DrawList& list, GLuint depth, const GLuint* b, const Eigen::Matrix4f& light_vp) {
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);  // slope-scaled: no shadow acne on surfaces nearly along the light
  for (bool transparent : {false, true})
    draw_batches(list, depth, b, transparent, [](const MeshBatch& m) { return m.casts_shadow; },
                 [&](const MeshBatch&, GLsizei n, GLsizei instances) {
                   glUniformMatrix4fv(glGetUniformLocation(depth, "view_projection"), 1, GL_FALSE, light_vp.data());
                   glDrawArraysInstanced(GL_TRIANGLES, 0, n, instances);
                 });
  glDisable(GL_POLYGON_OFFSET_FILL);
}

// the camera's matrices and the light's, and whether shadows are drawn this frame
struct Views {
  Eigen::Matrix4f vp, view, light_vp;
  bool shadows;
};

// the opaque or the transparent mesh batches that do (shadowed) or do not receive shadows, with program p
void draw_meshes(const DrawList& list, GLuint p, const GLuint* b, const Views& v, bool transparent, bool shadowed) {
  glUseProgram(p);
  glUniformMatrix4fv(glGetUniformLocation(p, "view_projection"), 1, GL_FALSE, v.vp.data());
  glUniformMatrix4fv(glGetUniformLocation(p, "view"), 1, GL_FALSE, v.view.data());
  glUniformMatrix4fv(glGetUniformLocation(p, "light_view_projection"), 1, GL_FALSE, v.light_vp.data());
  glUniform1i(glGetUniformLocation(p, "shadow_map"), 0);
  glUniform1f(glGetUniformLocation(p, "shadow_radius"), kShadowSoftness);
  glUniform1f(glGetUniformLocation(p, "shadow_strength"), kShadowStrength);
  auto wanted = [&](const MeshBatch& m) { return (v.shadows && m.receives_shadow) == shadowed; };
  draw_batches(list, p, b, transparent, wanted, [&](const MeshBatch& m, GLsizei n, GLsizei instances) {
    glUniform1f(glGetUniformLocation(p, "edge_darkening"), 0.0f);
    glUniform1f(glGetUniformLocation(p, "lit"), m.lit ? 1.0f : 0.0f);
    if (m.wireframe_overlay) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 1.0f);
    }
    glDrawArraysInstanced(GL_TRIANGLES, 0, n, instances);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (m.wireframe_overlay) {
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glUniform1f(glGetUniformLocation(p, "edge_darkening"), 0.45f);
      glDrawArraysInstanced(GL_TRIANGLES, 0, n, instances);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
  });
}

void draw_lines(const DrawList& list, GLuint line, const GLuint* b, const Eigen::Matrix4f& vp) {
  for (const LineBatch* lines : {&list.glyph_lines, &list.lines}) {
    if (lines->points.empty()) continue;
    glUseProgram(line);
    glUniformMatrix4fv(glGetUniformLocation(line, "view_projection"), 1, GL_FALSE, vp.data());
    upload(b[0], lines->points);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    upload(b[1], lines->colours);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines->points.size()));
  }
}

// the 2-D overlay in pixels, with the labels' boxes and text added, over everything
void draw_overlay(Overlay overlay, GLuint program, const GLuint* b, int w, int h) {
  if (overlay.points.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program);
  glUniform2f(glGetUniformLocation(program, "viewport"), float(w), float(h));
  upload(b[0], overlay.points);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  upload(b[1], overlay.colours);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(overlay.points.size()));
  glEnable(GL_DEPTH_TEST);
}
}  // namespace

void Renderer::draw(const DrawList& list, Quality quality) {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  GLint target = 0;  // the default framebuffer, or draw_kept's
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  GLuint* b = gl_->buffers;
  glBindVertexArray(gl_->vao);
  const bool full = quality == Quality::kFull, shadows = full && has_receiver(list);
  const Views v{view_projection(list, w, h).cast<float>(), list.camera.view().cast<float>(),
                shadows ? light_view_projection(list) : Eigen::Matrix4f::Identity(), shadows};
  if (shadows) {
    gl_->shadow.ensure(kShadowMapSize, context_.name());
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->shadow.framebuffer());
    glViewport(0, 0, kShadowMapSize, kShadowMapSize);
    draw_shadow_casters(list, gl_->depth, b, v.light_vp);
  }
  const bool antialias = full && gl_->samples > 0;
  if (antialias) gl_->multisampled.ensure(w, h, gl_->samples, context_.name());
  glBindFramebuffer(GL_FRAMEBUFFER, antialias ? gl_->multisampled.framebuffer() : GLuint(target));
  glViewport(0, 0, w, h);
  glClearColor(list.background.x(), list.background.y(), list.background.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadows ? gl_->shadow.texture() : 0);

  glDisable(GL_BLEND);  // opaque instances: blending them changes nothing and costs llvmpipe a read per fragment
  draw_meshes(list, gl_->mesh, b, v, false, false);
  if (shadows) draw_meshes(list, gl_->shadowed, b, v, false, true);
  glEnable(GL_BLEND);
  draw_lines(list, gl_->line, b, v.vp);
  glDepthMask(GL_FALSE);
  draw_meshes(list, gl_->mesh, b, v, true, false);
  if (shadows) draw_meshes(list, gl_->shadowed, b, v, true, true);
  glDepthMask(GL_TRUE);

  Overlay overlay = list.overlay;
  for (const auto& l : list.labels) {
    const Eigen::Vector2d p = project(list, l.at, w, h);
    overlay.rect(float(p.x() - 4), float(p.y() - 4), float(p.x() + 6 + 12 * l.text.size()), float(p.y() + 18), {1, 1, 1, 0.85f});
    overlay.text(float(p.x()), float(p.y()), l.text, l.colour, 2.0f);
  }
  draw_overlay(std::move(overlay), gl_->overlay, b, w, h);
  if (antialias) {  // the samples of each pixel averaged into the target
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->multisampled.framebuffer());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  // no glFinish here: the studio draws its UI after the scene, and llvmpipe then rasterises both in one go
  // (a finish in between costs a second pass over the frame and OSMesa's copy to the buffer);
  // read_pixels and finish wait for it, a window's buffer swap does
}

void Renderer::draw_kept(const DrawList& list, bool redraw) {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  Gl& g = *gl_;
  if (g.kept.ensure(w, h, 0, context_.name())) g.kept_drawn = false;
  if (redraw || !g.kept_drawn) {
    glBindFramebuffer(GL_FRAMEBUFFER, g.kept.framebuffer());
    draw(list, Quality::kFull);
    g.kept_drawn = true;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.kept.framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::finish() const {
  load_gl(context_);
  glFinish();
}

std::vector<float> Renderer::read_depth(const DrawList& list, const Eigen::Matrix4d& view_projection) {
  load_gl(context_);
  const int w = context_.width(), h = context_.height();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(gl_->vao);
  glViewport(0, 0, w, h);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const Eigen::Matrix4f vp = view_projection.cast<float>();
  draw_batches(list, gl_->depth, gl_->buffers, false, [](const MeshBatch&) { return true; },
               [&](const MeshBatch&, GLsizei n, GLsizei instances) {
                 glUniformMatrix4fv(glGetUniformLocation(gl_->depth, "view_projection"), 1, GL_FALSE, vp.data());
                 glDrawArraysInstanced(GL_TRIANGLES, 0, n, instances);
               });
  std::vector<float> rows(static_cast<std::size_t>(w) * h), depth(rows.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, rows.data());
  for (int y = 0; y < h; ++y)  // GL's first row is the bottom one
    std::copy_n(&rows[static_cast<std::size_t>(h - 1 - y) * w], w, &depth[static_cast<std::size_t>(y) * w]);
  return depth;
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
