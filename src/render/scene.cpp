// Scene files and the geometry each layer contributes: part, skeleton, T glyphs, gripper, contacts, pile, grid.
#include "pinch/render/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "pinch/core/error.h"
#include "pinch/core/gripper.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/part.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"
#include "pinch/io/pile_file.h"
#include "pinch/render/colour_map.h"

namespace pinch::render {
namespace {

using nlohmann::json;

Eigen::Matrix4f to_matrix(const Eigen::Isometry3d& T, double scale = 1.0) {
  Eigen::Matrix4d m = T.matrix();
  m.block<3, 3>(0, 0) *= scale;
  return m.cast<float>();
}

MeshBatch mesh_batch(const core::Mesh& mesh) {
  MeshBatch b;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]], c1 = mesh.vertices[f[1]], c2 = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (c1 - a).cross(c2 - a).normalized();
    for (const auto& v : {a, c1, c2}) {
      b.positions.push_back(v.cast<float>());
      b.normals.push_back(n.cast<float>());
    }
  }
  return b;
}

// a box from `from` to `to` of square cross-section `width`, as a pose of the unit cube
Eigen::Matrix4f bar(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width) {
  const Eigen::Vector3d axis = to - from;
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(z).normalized();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x * width;
  m.block<3, 1>(0, 1) = z.cross(x) * width;
  m.block<3, 1>(0, 2) = axis;
  m.block<3, 1>(0, 3) = (from + to) / 2;
  return m.cast<float>();
}

void add_box(MeshBatch& cubes, const Eigen::Isometry3d& T, const core::GripperBox& box, const Eigen::Vector4f& c) {
  Eigen::Isometry3d B = T * Eigen::Translation3d(box.centre);
  Eigen::Matrix4d m = B.matrix();
  for (int k = 0; k < 3; ++k) m.block<3, 1>(0, k) *= 2 * box.half_extent[k];
  cubes.instance_poses.push_back(m.cast<float>());
  cubes.instance_colours.push_back(c);
}

Camera standard_view(ViewDirection view, const Eigen::AlignedBox3d& box, double aspect) {
  Camera cam;
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(1.0, box.diagonal().norm() / 2);
  Eigen::Vector3d dir;
  if (view == ViewDirection::kTop) dir = Eigen::Vector3d::UnitZ(), cam.up = Eigen::Vector3d::UnitY();
  else if (view == ViewDirection::kFront) dir = -Eigen::Vector3d::UnitY(), cam.up = Eigen::Vector3d::UnitZ();
  else dir = Eigen::Vector3d(1, -1, 0.8).normalized(), cam.up = Eigen::Vector3d::UnitZ();
  const double half = cam.fov_deg * M_PI / 360.0;
  const double fit = radius / std::sin(std::min(half, std::atan(std::tan(half) * aspect)));
  cam.target = centre;
  cam.eye = centre + dir * fit * 0.8;  // the bounding sphere is loose for long parts
  return cam;
}

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || base.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base).parent_path() / p).lexically_normal().string();
}

}  // namespace

SceneData load_scene_data(const Scene& s) {
  SceneData d;
  if (!s.part.empty()) d.part = geom::load_part(s.part, io::parse_units(s.units));
  if (!s.pile.empty()) {
    d.pile = io::read_pile(s.pile);
    // the pile names its part as `pinch pile` was given it: from the working folder, else beside the pile file
    const std::string f = std::filesystem::exists(d.pile->part_file) ? d.pile->part_file : resolve(s.pile, d.pile->part_file);
    if (!d.part) d.part = geom::load_part(f, io::parse_units(s.units));
  }
  if (!s.skeleton.empty()) d.skeleton = io::read_skeleton(s.skeleton);
  if (!s.grasps.empty()) {
    if (s.grasps.size() > 3 && s.grasps.substr(s.grasps.size() - 3) == ".h5") d.database = io::read_grasp_db(s.grasps);
    else d.selection = io::read_grasp_selection(s.grasps);
  }
  if (!s.pile_grasps.empty()) d.pile_selection = io::read_grasp_selection(s.pile_grasps);
  if (!s.gripper.empty()) d.gripper = io::read_gripper(s.gripper);
  else if (d.database) d.gripper = io::parse_gripper(d.database->gripper_json, s.grasps);
  else if (d.selection) d.gripper = io::parse_gripper(d.selection->gripper_json, s.grasps);
  else if (d.pile_selection) d.gripper = io::parse_gripper(d.pile_selection->gripper_json, s.pile_grasps);
  return d;
}

DrawList build_draw_list(const Scene& s) { return build_draw_list(s, load_scene_data(s)); }

DrawList build_draw_list(const Scene& s, const SceneData& d) {
  DrawList list;
  list.background = s.background;
  Eigen::AlignedBox3d box;
  MeshBatch cubes = unit_cube();
  const Eigen::Vector4f ink = colours::kInk;
  const std::optional<geom::Part>& part = d.part;
  const std::optional<core::Pile>& pile = d.pile;
  const core::GripperSpec gs = d.gripper ? *d.gripper : core::GripperSpec{};
  // glyphs, nodes, contacts and the grid are sized for parts of about kDrawnPartDiagonal and shrink with smaller
  // ones, so that a 12 mm nut is not hidden under 12 mm glyphs
  const double k = part ? std::min(1.0, part->report.bounds.diagonal() / kDrawnPartDiagonal) : 1.0;

  if (part && !pile) {
    MeshBatch m = mesh_batch(part->mesh);
    m.instance_poses.push_back(Eigen::Matrix4f::Identity());
    m.instance_colours.push_back({colours::kPart.x(), colours::kPart.y(), colours::kPart.z(), float(std::clamp(s.part_alpha, 0.05, 1.0))});
    m.wireframe_overlay = s.wireframe;
    list.meshes.push_back(std::move(m));
    for (const auto& v : part->mesh.vertices) box.extend(v);
  }

  if (d.skeleton) {
    const core::Skeleton& sk = *d.skeleton;
    const double w = 1.2 * k;
    for (const auto& seg : sk.segments) {
      cubes.instance_poses.push_back(bar(sk.nodes[seg[0]], sk.nodes[seg[1]], w));
      cubes.instance_colours.push_back(colours::kSkeletonSegment);
    }
    for (const auto& n : sk.nodes) {
      cubes.instance_poses.push_back(to_matrix(Eigen::Isometry3d(Eigen::Translation3d(n)), 3.0 * k));
      cubes.instance_colours.push_back(colours::kSkeletonNode);
      box.extend(n);
    }
  }

  if (d.database || d.selection) {
    // glyphs: (pose, value) of every shown grasp; contacts of the inspected one
    struct Glyph { Eigen::Isometry3d pose; double value; };
    std::vector<Glyph> glyphs;
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> contacts;
    std::optional<Eigen::Isometry3d> inspected;
    if (d.database) {
      const core::GraspSet& set = *d.database;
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
    } else {
      const io::GraspSelection& set = *d.selection;
      for (const auto& g : set.grasps)
        glyphs.push_back({g.pose, s.colour_by == ColourBy::kStability ? g.q : s.colour_by == ColourBy::kRobustness ? g.r : g.Q});
      const long pick = s.inspect == kInspectBest ? 0 : s.inspect;  // a set is stored best first
      if (pick >= 0) {
        if (pick >= static_cast<long>(set.grasps.size())) throw core::InputError(s.grasps, "inspect", "no such grasp");
        inspected = set.grasps[pick].pose;
      }
    }
    double vmax = 0.0;
    for (const auto& g : glyphs) vmax = std::max(vmax, std::isfinite(g.value) ? g.value : 0.0);
    if (vmax <= 0) vmax = 1.0;
    // thousands of glyphs (every sample shown) are drawn as lines: 4 vertices a glyph instead of 72, which keeps
    // the studio interactive on llvmpipe; fewer are solid bars, as in the paper's figures
    const bool as_lines = glyphs.size() > kSolidGlyphLimit;
    for (const auto& g : glyphs) {
      const double t = std::clamp(std::isfinite(g.value) ? g.value / vmax : 0.0, 0.0, 1.0);
      const double len = s.glyph_size * k * (0.25 + 0.75 * t), width = std::max(0.4 * k, len * 0.08);
      const Eigen::Vector3d p = g.pose.translation(), x = g.pose.linear().col(0), z = g.pose.linear().col(2);
      const Eigen::Vector3f c = quality_colour(t);
      const Eigen::Vector4f rgba(c.x(), c.y(), c.z(), 1.0f);
      // T glyph (Fig. 6): the bar along the pinching direction at the grasp point, the stem back along -a
      if (as_lines) {
        for (const Eigen::Vector3d& q : {Eigen::Vector3d(p - x * len / 2), Eigen::Vector3d(p + x * len / 2), Eigen::Vector3d(p - z * len), p})
          list.glyph_lines.points.push_back(q.cast<float>());
        list.glyph_lines.colours.insert(list.glyph_lines.colours.end(), 4, rgba);
      } else {
        cubes.instance_poses.push_back(bar(p - x * len / 2, p + x * len / 2, width));
        cubes.instance_colours.push_back(rgba);
        cubes.instance_poses.push_back(bar(p - z * len, p, width));
        cubes.instance_colours.push_back(rgba);
      }
      box.extend(p);
    }
    if (inspected) {
      for (const auto& solid : core::open_gripper_solids(gs))
        add_box(cubes, *inspected, solid, colours::kGripper);
      if (part) {
        // the cross-section of this grasp (plane y = 0 of the gripper frame, the plane the fingers close in),
        // within the gripper's reach, as in Fig. 5
        const double reach = std::max(gs.max_opening, gs.finger_length + gs.insertion_depth);
        std::vector<geom::SectionSegment> section;
        geom::slice_plane(part->mesh, geom::triangles_near(part->mesh, inspected->translation(), reach), *inspected, section);
        for (const auto& seg : section)
          for (const auto& q : {seg.a, seg.b}) {
            list.lines.points.push_back((*inspected * Eigen::Vector3d(q.x(), 0, q.y())).cast<float>());
            list.lines.colours.push_back(colours::kSection);
          }
      }
      for (const auto& [p, n] : contacts) {
        cubes.instance_poses.push_back(to_matrix(Eigen::Isometry3d(Eigen::Translation3d(p)), 2.0 * k));
        cubes.instance_colours.push_back(colours::kContact);
        list.lines.points.push_back(p.cast<float>());
        list.lines.points.push_back((p - n * 8.0 * k).cast<float>());
        list.lines.colours.insert(list.lines.colours.end(), 2, colours::kContactNormal);
      }
    }
    if (s.legend) {
      const float x0 = float(s.width) - 60, y0 = 40, h = 200;
      for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3f c = quality_colour(1.0 - k / 49.0);
        list.overlay.rect(x0, y0 + h * k / 50, x0 + 20, y0 + h * (k + 1) / 50 + 0.5f, {c.x(), c.y(), c.z(), 1.0f});
      }
      std::ostringstream top;
      top.precision(3);
      top << vmax;
      list.overlay.text(x0 - 30, y0 - 22, name(s.colour_by) + (" " + top.str()), ink, 1.5f);
      list.overlay.text(x0 + 24, y0 + h - 10, "0", ink, 1.5f);
    }
  }

  if (pile) {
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
        list.labels.push_back({pile->poses[i] * part->report.centre_of_mass + Eigen::Vector3d(0, 0, 25), std::to_string(k), ink});
      if (d.pile_options->first_gripper)
        for (const auto& solid : core::open_gripper_solids(gs))
          add_box(cubes, *d.pile_options->first_gripper, solid, colours::kGripper);
    }
    MeshBatch m = mesh_batch(part->mesh);
    for (std::size_t i = 0; i < pile->poses.size(); ++i) {
      m.instance_poses.push_back(to_matrix(pile->poses[i]));
      const Eigen::Vector3f c = rank[i] > 0 ? quality_colour(0.35 + 0.6 * (1.0 - (rank[i] - 1) / 15.0))
                                : rank[i] < 0 ? colours::kEliminated : colours::kNotCandidate;
      m.instance_colours.push_back({c.x(), c.y(), c.z(), 1.0f});
      for (const auto& v : part->mesh.vertices) box.extend(pile->poses[i] * v);
    }
    list.meshes.push_back(std::move(m));
  }

  if (s.grid) {
    // a ground grid under the scene (world z = 0 for piles, the part's lowest point otherwise): 10 mm lines, or 5,
    // 2 or 1 mm under a small part
    const double step = 10.0 * k >= 10.0 ? 10.0 : 10.0 * k >= 5.0 ? 5.0 : 10.0 * k >= 2.0 ? 2.0 : 1.0;
    const double z = pile ? 0.0 : (box.isEmpty() ? 0.0 : box.min().z());
    const double ext = box.isEmpty() ? 100.0 : std::ceil(box.diagonal().head<2>().norm() * 0.75 / step) * step;
    const Eigen::Vector3d c = box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(box.center());
    const double cx = std::round(c.x() / step) * step, cy = std::round(c.y() / step) * step;
    for (double t = -ext; t <= ext + 1e-9; t += step) {
      const Eigen::Vector4f col = std::abs(t) < 1e-9 ? colours::kGridAxis : colours::kGridLine;
      for (const auto& [a, b] : {std::pair{Eigen::Vector3d(cx + t, cy - ext, z), Eigen::Vector3d(cx + t, cy + ext, z)},
                                 std::pair{Eigen::Vector3d(cx - ext, cy + t, z), Eigen::Vector3d(cx + ext, cy + t, z)}}) {
        list.lines.points.push_back(a.cast<float>());
        list.lines.points.push_back(b.cast<float>());
        list.lines.colours.push_back(col);
        list.lines.colours.push_back(col);
      }
    }
  }
  if (!cubes.instance_poses.empty()) list.meshes.push_back(std::move(cubes));
  if (box.isEmpty()) box.extend(Eigen::Vector3d(-50, -50, -50)), box.extend(Eigen::Vector3d(50, 50, 50));
  list.camera = s.view == ViewDirection::kCamera ? (s.camera ? *s.camera : Camera{}) : standard_view(s.view, box, double(s.width) / s.height);
  return list;
}

void read_display_fields(io::JsonFields& f, Scene& s) {
  s.part_alpha = f.number_or("part_alpha", s.part_alpha, 0.0, 1.0);
  s.wireframe = f.boolean_or("wireframe", s.wireframe);
  const auto filter = parse_glyph_filter(f.string_or("filter", name(s.filter)));
  if (!filter) f.fail("filter", expected_glyph_filters());
  s.filter = *filter;
  s.top_percent = f.number_or("top_percent", s.top_percent, 0.0, 100.0);
  if (!(s.top_percent > 0)) f.fail("top_percent", "expected 0 < share <= 100");
  const auto colour_by = parse_colour_by(f.string_or("colour_by", name(s.colour_by)));
  if (!colour_by) f.fail("colour_by", expected_colour_by());
  s.colour_by = *colour_by;
}

Scene read_scene(const std::string& path) {
  // every field through the strict reader: a wrong type or an out-of-range number is a refusal naming the field,
  // never an exception of the JSON library or a float-to-int overflow
  const json j = io::parse_json(io::read_file(path), path);
  io::JsonFields f(j, path);
  f.expect("format", "pinch-scene");
  f.integer("version", 1, 1);
  Scene s;
  if (f.has("size")) {
    const auto& z = f.raw("size");
    if (!z.is_array() || z.size() != 2 || !z[0].is_number_integer() || !z[1].is_number_integer())
      f.fail("size", "expected [width, height] in pixels");
    const long w = z[0].get<long>(), h = z[1].get<long>();
    if (w < 1 || h < 1 || w > 8192 || h > 8192) f.fail("size", "1 to 8192 pixels each way");
    s.width = int(w), s.height = int(h);
  }
  const auto view = parse_view_direction(f.string_or("view", name(s.view)));
  if (!view) f.fail("view", expected_view_directions());
  s.view = *view;
  if (f.has("camera")) {
    io::JsonFields c(f.raw("camera"), path, "camera");
    Camera cam;
    cam.eye = io::vec3(c.raw("eye"), path, "camera.eye");
    cam.target = io::vec3(c.raw("target"), path, "camera.target");
    if (c.has("up")) cam.up = io::vec3(c.raw("up"), path, "camera.up");
    cam.fov_deg = c.number_or("fov_deg", cam.fov_deg, 1.0 + 1e-9, 170.0 - 1e-9);
    c.finish();
    if ((cam.eye - cam.target).norm() < 1e-9) f.fail("camera", "eye and target coincide");
    s.camera = cam;
  }
  if (f.has("background")) {
    s.background = io::vec3(f.raw("background"), path, "background").cast<float>();
    if (s.background.minCoeff() < 0 || s.background.maxCoeff() > 1) f.fail("background", "expected colours 0 to 1");
  }
  const auto file = [&](const char* k) { return f.has(k) ? resolve(path, f.string(k)) : std::string(); };
  s.part = file("part");
  s.skeleton = file("skeleton");
  s.grasps = file("grasps");
  s.gripper = file("gripper");
  s.pile = file("pile");
  s.pile_grasps = file("pile_grasps");
  s.units = f.string_or("units", s.units);
  read_display_fields(f, s);
  s.glyph_size = f.number_or("glyph_size", s.glyph_size, 0.0, 1e4);
  if (!(s.glyph_size > 0 && s.glyph_size < 1e4)) f.fail("glyph_size", "expected mm > 0");
  s.inspect = f.has("inspect") ? f.integer("inspect", kInspectBest, std::numeric_limits<int>::max()) : s.inspect;
  s.candidates = int(f.has("candidates") ? f.integer("candidates", 0, 1000) : s.candidates);
  s.grid = f.boolean_or("grid", s.grid);
  s.legend = f.boolean_or("legend", s.legend);
  f.string_or("units_note", "");
  f.finish();
  return s;
}

void write_scene(const std::string& path, const Scene& s) {
  json j{{"format", "pinch-scene"}, {"version", 1}, {"units_note", "mm, world frame z up; part frame = world unless in a pile"},
         {"size", {s.width, s.height}}, {"view", name(s.view)}, {"background", {s.background.x(), s.background.y(), s.background.z()}},
         {"units", s.units}, {"part_alpha", s.part_alpha}, {"wireframe", s.wireframe}, {"filter", name(s.filter)}, {"top_percent", s.top_percent},
         {"colour_by", name(s.colour_by)}, {"glyph_size", s.glyph_size}, {"inspect", s.inspect}, {"candidates", s.candidates},
         {"grid", s.grid}, {"legend", s.legend}};
  for (const auto& [k, v] : {std::pair{"part", s.part}, {"skeleton", s.skeleton}, {"grasps", s.grasps}, {"gripper", s.gripper},
                             {"pile", s.pile}, {"pile_grasps", s.pile_grasps}})
    if (!v.empty()) j[k] = std::filesystem::absolute(v).string();
  if (s.camera)
    j["camera"] = {{"eye", {s.camera->eye.x(), s.camera->eye.y(), s.camera->eye.z()}},
                   {"target", {s.camera->target.x(), s.camera->target.y(), s.camera->target.z()}},
                   {"up", {s.camera->up.x(), s.camera->up.y(), s.camera->up.z()}}, {"fov_deg", s.camera->fov_deg}};
  io::write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace pinch::render
