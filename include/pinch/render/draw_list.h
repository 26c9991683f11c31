// What the renderer draws, as plain geometry in the world frame (mm): built from a Scene, drawn by a Renderer.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::render {

/// Look-at camera, world frame, mm; vertical field of view in degrees.
struct Camera {
  Eigen::Vector3d eye{300, -300, 300}, target{0, 0, 0}, up{0, 0, 1};
  double fov_deg = 30.0;
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect, double near_mm, double far_mm) const;
};

/// One triangle mesh drawn once per instance (instanced): flat normals, per-instance pose and RGBA colour.
struct MeshBatch {
  std::vector<Eigen::Vector3f> positions, normals;  ///< three per triangle
  std::vector<Eigen::Matrix4f> instance_poses;      ///< world_T_mesh
  std::vector<Eigen::Vector4f> instance_colours;    ///< RGBA; alpha < 1 draws in the transparent pass
  bool wireframe_overlay = false;                    ///< draw the triangle edges over the shading
  bool casts_shadow = true;      ///< into the overhead light's shadow map (when the list has a receiver)
  bool receives_shadow = false;  ///< darkened where a caster lies between it and the overhead light
  bool lit = true;               ///< false: unshaded, its colour as it is (the ground)
};

struct LineBatch {
  std::vector<Eigen::Vector3f> points;   ///< two per segment, world frame
  std::vector<Eigen::Vector4f> colours;  ///< one per point
};

/// 2-D overlay in pixels, origin top left: filled triangles (legend bars, text from stb_easy_font).
struct Overlay {
  std::vector<Eigen::Vector2f> points;   ///< three per triangle
  std::vector<Eigen::Vector4f> colours;  ///< one per point
  void rect(float x0, float y0, float x1, float y1, const Eigen::Vector4f& c);
  /// Text at (x, y) in pixels, `scale` × stb_easy_font's 7-pixel-high glyphs.
  void text(float x, float y, const std::string& s, const Eigen::Vector4f& c, float scale = 2.0f);
};

struct DrawList {
  Camera camera;
  Eigen::Vector3f background{1.0f, 1.0f, 1.0f};
  std::vector<MeshBatch> meshes;
  LineBatch lines;        ///< skeleton sections, contact normals, the grid
  LineBatch glyph_lines;  ///< T glyphs drawn as lines (many of them): four points a glyph, bar then stem
  Overlay overlay;
  /// Text anchored at world points (numbers of picking options): placed in the overlay at their projections.
  struct Label { Eigen::Vector3d at; std::string text; Eigen::Vector4f colour; };
  std::vector<Label> labels;
};

/// While the view moves, the studio draws at most this many line glyphs: every k-th, so that orbiting a dense set
/// stays interactive on llvmpipe, whose cost grows with the number of segments; a still view draws them all.
constexpr std::size_t kGlyphsWhileMoving = 30000;

/// The list with every k-th line glyph, k the smallest stride that keeps at most `max_glyphs`, and a note in the
/// overlay saying so; every other layer as it is. The list itself when it has no more than `max_glyphs`.
DrawList thin_glyphs(const DrawList& list, std::size_t max_glyphs);

/// A mesh as flat-shaded triangles (its face normals), with no instance yet.
MeshBatch mesh_batch(const core::Mesh& mesh);

/// A unit cube [-0.5, 0.5]^3 as 12 flat triangles: the building block of boxes and glyphs.
MeshBatch unit_cube();

}  // namespace pinch::render
