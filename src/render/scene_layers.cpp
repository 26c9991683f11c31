// The scene's layers (scene_layers.h): each adds its geometry to the draw list in the scene's frame (world, mm).
#include "scene_layers.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "glyph_geometry.h"
#include "pinch/core/error.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/part.h"
#include "pinch/render/colour_map.h"

namespace pinch::render {

namespace {
// the open gripper: the box gripper's boxes, or a described hand's meshes; each solid k at world_T_solid[k], about
// its bounding box's centre (as core::open_gripper_solids gives them)
void add_gripper(LayerTarget& t, const std::array<Eigen::Isometry3d, 3>& world_T_solid) {
  const auto boxes = core::open_gripper_solids(t.gripper);
  for (int k = 0; k < 3; ++k) {
    if (!t.gripper.meshes) {
      add_box(t.cubes, world_T_solid[k], core::GripperBox{Eigen::Vector3d::Zero(), boxes[k].half_extent}, colours::kGripper);
      continue;
    }
    MeshBatch b = mesh_batch(t.gripper.meshes->solids[k]);
    b.instance_poses.push_back(to_matrix(world_T_solid[k] * Eigen::Translation3d(-boxes[k].centre)));
    b.instance_colours.push_back(colours::kGripper);
    t.list.meshes.push_back(std::move(b));
  }
}
void add_gripper(LayerTarget& t, const Eigen::Isometry3d& world_T_gripper) {
  if (!t.gripper.meshes) {
    for (const auto& solid : core::open_gripper_solids(t.gripper)) add_box(t.cubes, world_T_gripper, solid, colours::kGripper);
    return;
  }
  std::array<Eigen::Isometry3d, 3> at;
  const auto boxes = core::open_gripper_solids(t.gripper);
  for (int k = 0; k < 3; ++k) at[k] = world_T_gripper * Eigen::Translation3d(boxes[k].centre);
  add_gripper(t, at);
}
}  // namespace

void add_part_layer(const Scene& s, const SceneData& d, LayerTarget& t) {
  const auto& part = d.part;
  if (!part || d.pile) return;
  MeshBatch m = mesh_batch(part->mesh);
  m.instance_poses.push_back(Eigen::Matrix4f::Identity());
  m.instance_colours.push_back({colours::kPart.x(), colours::kPart.y(), colours::kPart.z(), float(std::clamp(s.part_alpha, 0.05, 1.0))});
  m.wireframe_overlay = s.wireframe;
  t.list.meshes.push_back(std::move(m));
  for (const auto& v : part->mesh.vertices) t.box.extend(v);
}

void add_skeleton_layer(const SceneData& d, LayerTarget& t) {
  if (!d.skeleton) return;
  const core::Skeleton& sk = *d.skeleton;
  const double w = 1.2 * t.k;
  for (const auto& seg : sk.segments) {
    t.cubes.instance_poses.push_back(bar(sk.nodes[seg[0]], sk.nodes[seg[1]], w));
    t.cubes.instance_colours.push_back(colours::kSkeletonSegment);
  }
  for (const auto& n : sk.nodes) {
    t.cubes.instance_poses.push_back(to_matrix(Eigen::Isometry3d(Eigen::Translation3d(n)), 3.0 * t.k));
    t.cubes.instance_colours.push_back(colours::kSkeletonNode);
    t.box.extend(n);
  }
}

namespace {
// (pose, value) of every shown grasp; the inspected one's pose and contacts (point, normal)
struct Glyphs {
  struct Glyph {
    Eigen::Isometry3d pose;
    double value;
  };
  std::vector<Glyph> glyphs;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts;
  std::optional<Eigen::Isometry3d> inspected;
};

Glyphs database_glyphs(const Scene& s, const core::GraspSet& set) {
  Glyphs out;
  auto& [glyphs, contacts, inspected] = out;
  const auto& sc = set.scores;
  const std::vector<bool> shown = shown_samples(set, s.filter, s.top_percent);
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (shown[i]) glyphs.push_back({set.samples[i].pose, sc.present() ? measure(sc, i, s.colour_by) : 1.0});
  long pick = s.inspect;
  if (pick == kInspectBest && sc.present())
    pick = static_cast<long>(std::max_element(sc.Q.begin(), sc.Q.end()) - sc.Q.begin());
  if (pick >= 0) {
    if (pick >= static_cast<long>(set.samples.size())) throw core::InputError(s.grasps, "inspect", "no such sample");
    const auto& g = set.samples[pick];
    inspected = g.pose;
    for (std::uint32_t c = 0; c < g.contact_count; ++c)
      contacts.emplace_back(set.contacts[g.contact_begin + c].point, set.contacts[g.contact_begin + c].normal);
  }
  return out;
}

Glyphs selection_glyphs(const Scene& s, const core::GraspSelection& set) {
  Glyphs out;
  auto& [glyphs, contacts, inspected] = out;
  for (const auto& g : set.grasps)
    glyphs.push_back({g.pose, s.colour_by == "q" ? g.q : s.colour_by == "r" ? g.r : s.colour_by == "lambda" ? std::max(g.lambda, 0.0)
                              : s.colour_by == "Q" ? g.Q : 1.0});
  const long pick = s.inspect == kInspectBest ? 0 : s.inspect;  // a set is stored best first
  if (pick >= 0) {
    if (pick >= static_cast<long>(set.grasps.size())) throw core::InputError(s.grasps, "inspect", "no such grasp");
    inspected = set.grasps[pick].pose;
  }
  return out;
}

// the inspected grasp's gripper, its cross-section and its contacts with their normals
void add_inspected(const SceneData& d, const Glyphs& g, LayerTarget& t) {
  const auto& inspected = g.inspected;
  const auto& part = d.part;
  add_gripper(t, *inspected);
  if (part) {
    // the cross-section of this grasp (plane y = 0 of the gripper frame, the plane the fingers close in),
    // within the gripper's reach, as in Fig. 5
    const double reach = std::max(t.gripper.max_opening, t.gripper.finger_length + t.gripper.insertion_depth);
    std::vector<geom::SectionSegment> section;
    geom::slice_plane(part->mesh, geom::triangles_near(part->mesh, inspected->translation(), reach), *inspected, section);
    for (const auto& seg : section)
      for (const auto& q : {seg.a, seg.b}) {
        t.list.lines.points.push_back((*inspected * Eigen::Vector3d(q.x(), 0, q.y())).cast<float>());
        t.list.lines.colours.push_back(colours::kSection);
      }
  }
  for (const auto& [p, n] : g.contacts) {
    t.cubes.instance_poses.push_back(to_matrix(Eigen::Isometry3d(Eigen::Translation3d(p)), 2.0 * t.k));
    t.cubes.instance_colours.push_back(colours::kContact);
    t.list.lines.points.push_back(p.cast<float>());
    t.list.lines.points.push_back((p - n * 8.0 * t.k).cast<float>());
    t.list.lines.colours.insert(t.list.lines.colours.end(), 2, colours::kContactNormal);
  }
}

// the colour map's bar, from 0 to the largest value shown
void add_legend(const Scene& s, double vmax, LayerTarget& t) {
  const Eigen::Vector4f ink = colours::kInk;
  const float x0 = float(s.width) - 60, y0 = 40, h = 200;
  for (int band = 0; band < 50; ++band) {
    const Eigen::Vector3f c = quality_colour(1.0 - band / 49.0);
    t.list.overlay.rect(x0, y0 + h * band / 50, x0 + 20, y0 + h * (band + 1) / 50 + 0.5f, {c.x(), c.y(), c.z(), 1.0f});
  }
  std::ostringstream top;
  top.precision(3);
  top << vmax;
  t.list.overlay.text(x0 - 30, y0 - 22, name(s.colour_by) + (" " + top.str()), ink, 1.5f);
  t.list.overlay.text(x0 + 24, y0 + h - 10, "0", ink, 1.5f);
}
}  // namespace

void add_glyph_layer(const Scene& s, const SceneData& d, LayerTarget& t) {
  if (!d.database && !d.selection) return;
  const Glyphs shown = d.database ? database_glyphs(s, *d.database) : selection_glyphs(s, *d.selection);
  const auto& glyphs = shown.glyphs;
  double vmax = 0.0;
  for (const auto& g : glyphs) vmax = std::max(vmax, std::isfinite(g.value) ? g.value : 0.0);
  if (vmax <= 0) vmax = 1.0;
  // thousands of glyphs (every sample shown) are drawn as lines: 4 vertices a glyph instead of 72, which keeps
  // the studio interactive on llvmpipe; fewer are solid bars, as in the paper's figures
  const bool as_lines = glyphs.size() > kSolidGlyphLimit;
  for (const auto& g : glyphs) {
    const double m = std::clamp(std::isfinite(g.value) ? g.value / vmax : 0.0, 0.0, 1.0);
    const double len = TGlyph::length(m, s.glyph_size, t.k);
    const Eigen::Vector3f c = quality_colour(m);
    const Eigen::Vector4f rgba(c.x(), c.y(), c.z(), 1.0f);
    if (as_lines) add_glyph_lines(t.list.glyph_lines, g.pose, len, rgba);
    else add_glyph_bars(t.cubes, g.pose, len, TGlyph::width(len, t.k), rgba);
    t.box.extend(g.pose.translation());
  }
  if (shown.inspected) add_inspected(d, shown, t);
  if (s.legend) add_legend(s, vmax, t);
}

void add_pile_layer(const Scene& s, const SceneData& d, LayerTarget& t) {
  if (!d.pile) return;
  const auto& part = d.part;
  const auto& pile = d.pile;
  const Eigen::Vector4f ink = colours::kInk;
  // 0: not a candidate, -1: eliminated, k: k-th option (rated before rendering, see SceneData::pile_options)
  std::vector<int> rank(pile->poses.size(), 0);
  if (d.pile_options) {
    if (d.pile_options->rank.size() != pile->poses.size())
      throw core::InputError(s.pile, "pile_grasps", "the rating is of another pile");
    rank = d.pile_options->rank;
    std::vector<std::pair<int, std::size_t>> options;  // labels in option order: the first drawn under the others
    for (std::size_t i = 0; i < rank.size(); ++i)
      if (rank[i] > 0) options.emplace_back(rank[i], i);
    std::sort(options.begin(), options.end());
    for (const auto& [k, i] : options)
      t.list.labels.push_back({pile->poses[i] * part->report.centre_of_mass + Eigen::Vector3d(0, 0, 25), std::to_string(k), ink});
    if (d.pile_options->first_gripper && !d.gripper_solids) add_gripper(t, *d.pile_options->first_gripper);
  }
  if (d.gripper_solids) add_gripper(t, *d.gripper_solids);
  MeshBatch m = mesh_batch(part->mesh);
  m.receives_shadow = true;  // parts lying on parts: the shadows show which is on top
  for (std::size_t i = 0; i < pile->poses.size(); ++i) {
    m.instance_poses.push_back(to_matrix(pile->poses[i]));
    const Eigen::Vector3f c = rank[i] > 0 ? quality_colour(0.35 + 0.6 * (1.0 - (rank[i] - 1) / 15.0))
                              : rank[i] < 0 ? colours::kEliminated : colours::kNotCandidate;
    m.instance_colours.push_back({c.x(), c.y(), c.z(), 1.0f});
    for (const auto& v : part->mesh.vertices) t.box.extend(pile->poses[i] * v);
  }
  t.list.meshes.push_back(std::move(m));
}

namespace {
// an upward rectangle [x0, x1] x [y0, y1] at height z, two triangles; nothing if it is empty
void add_quad(MeshBatch& m, double x0, double y0, double x1, double y1, double z) {
  if (!(x1 > x0 && y1 > y0)) return;
  for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}}) {
    m.positions.emplace_back(float(x), float(y), float(z));
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
  }
}
}  // namespace

void add_grid_layer(const SceneData& d, LayerTarget& t) {
  const auto& pile = d.pile;
  // a ground grid under the scene (world z = 0 for piles, the part's lowest point otherwise): 10 mm lines, or 5,
  // 2 or 1 mm under a small part
  const double step = 10.0 * t.k >= 10.0 ? 10.0 : 10.0 * t.k >= 5.0 ? 5.0 : 10.0 * t.k >= 2.0 ? 2.0 : 1.0;
  const double z = pile ? 0.0 : (t.box.isEmpty() ? 0.0 : t.box.min().z());
  const double ext = t.box.isEmpty() ? 100.0 : std::ceil(t.box.diagonal().head<2>().norm() * 0.75 / step) * step;
  const Eigen::Vector3d c = t.box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(t.box.center());
  const double cx = std::round(c.x() / step) * step, cy = std::round(c.y() / step) * step;
  // the ground the grid lies on: unshaded, a little below the lines so that they stay on top. Only the square
  // under the scene, widened by how far a shadow of the overhead light can reach, receives shadows: the shadow
  // lookups are most of a frame's cost on llvmpipe, and the rest of the ground needs none
  const double gz = z - 0.3 * t.k, reach = t.box.isEmpty() ? 0.0 : 0.5 * t.box.sizes().z() + 0.05 * t.box.diagonal().norm();
  const double x0 = cx - ext, y0 = cy - ext, x1 = cx + ext, y1 = cy + ext;
  const bool any = !t.box.isEmpty();
  const double ix0 = any ? std::max(x0, t.box.min().x() - reach) : x0, iy0 = any ? std::max(y0, t.box.min().y() - reach) : y0;
  const double ix1 = any ? std::min(x1, t.box.max().x() + reach) : x0, iy1 = any ? std::min(y1, t.box.max().y() + reach) : y0;
  MeshBatch shadowed, plain;
  add_quad(shadowed, ix0, iy0, ix1, iy1, gz);
  add_quad(plain, x0, y0, x1, iy0, gz);  // the strips around it
  add_quad(plain, x0, iy1, x1, y1, gz);
  add_quad(plain, x0, iy0, ix0, iy1, gz);
  add_quad(plain, ix1, iy0, x1, iy1, gz);
  for (MeshBatch* g : {&shadowed, &plain}) {
    g->instance_poses.push_back(Eigen::Matrix4f::Identity());
    g->instance_colours.push_back(colours::kGround);
    g->lit = false, g->casts_shadow = false, g->receives_shadow = g == &shadowed;
    t.list.meshes.push_back(std::move(*g));
  }
  for (double u = -ext; u <= ext + 1e-9; u += step) {
    const Eigen::Vector4f col = std::abs(u) < 1e-9 ? colours::kGridAxis : colours::kGridLine;
    for (const auto& [a, b] : {std::pair{Eigen::Vector3d(cx + u, cy - ext, z), Eigen::Vector3d(cx + u, cy + ext, z)},
                               std::pair{Eigen::Vector3d(cx - ext, cy + u, z), Eigen::Vector3d(cx + ext, cy + u, z)}}) {
      t.list.lines.points.push_back(a.cast<float>());
      t.list.lines.points.push_back(b.cast<float>());
      t.list.lines.colours.push_back(col);
      t.list.lines.colours.push_back(col);
    }
  }
}

}  // namespace pinch::render
