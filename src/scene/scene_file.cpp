// Scene files (pinch-scene): the strict reader and the writer, and the data of the files a scene names.
#include "pinch/scene/scene_file.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>

#include "pinch/core/atomic_file.h"
#include "pinch/core/error.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"
#include "pinch/io/pile_file.h"

namespace pinch::scene {
namespace {

using nlohmann::json;

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || base.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(base).parent_path() / p).lexically_normal().string();
}

}  // namespace

SceneData load_scene_data(const Scene& s) {
  SceneData d;
  // a picture does not show the self-intersection count, the slowest step of loading a scan
  geom::LoadOptions load;
  load.units = io::parse_units(s.units);
  load.repair.count_self_intersections = false;
  if (!s.part.empty()) d.part = geom::load_part(s.part, load);
  if (!s.pile.empty()) {
    d.pile = io::read_pile(s.pile);
    // the pile names its part as `pinch pile` was given it: from the working folder, else beside the pile file
    const std::string f = std::filesystem::exists(d.pile->part_file) ? d.pile->part_file : resolve(s.pile, d.pile->part_file);
    if (!d.part) d.part = geom::load_part(f, load);
  }
  if (!s.skeleton.empty()) d.skeleton = io::read_skeleton(s.skeleton);
  if (!s.grasps.empty()) {
    if (s.grasps.size() > 3 && s.grasps.substr(s.grasps.size() - 3) == ".h5") d.database = io::read_grasp_db(s.grasps);
    else d.selection = io::read_grasp_selection(s.grasps);
  }
  if (!s.pile_grasps.empty()) d.pile_selection = io::read_grasp_selection(s.pile_grasps);
  if (!s.gripper.empty()) d.gripper = describe::read_gripper_file(s.gripper);
  else if (d.database) d.gripper = describe::parse_gripper_file(d.database->gripper_json, s.grasps, ".");
  else if (d.selection) d.gripper = describe::parse_gripper_file(d.selection->gripper_json, s.grasps, ".");
  else if (d.pile_selection) d.gripper = describe::parse_gripper_file(d.pile_selection->gripper_json, s.pile_grasps, ".");
  return d;
}

render::DrawList load_and_build(const Scene& s) { return render::build_draw_list(s, load_scene_data(s)); }

void read_display_fields(io::JsonFields& f, Scene& s) {
  s.part_alpha = f.number_or("part_alpha", s.part_alpha, 0.0, 1.0);
  s.wireframe = f.boolean_or("wireframe", s.wireframe);
  const auto filter = render::parse_glyph_filter(f.string_or("filter", render::name(s.filter)));
  if (!filter) f.fail("filter", render::expected_glyph_filters());
  s.filter = *filter;
  s.top_percent = f.number_or("top_percent", s.top_percent, 0.0, 100.0);
  if (!(s.top_percent > 0)) f.fail("top_percent", "expected 0 < share <= 100");
  const auto colour_by = render::parse_colour_by(f.string_or("colour_by", render::name(s.colour_by)));
  if (!colour_by) f.fail("colour_by", render::expected_colour_by());
  s.colour_by = *colour_by;
}

Scene read_scene(const std::string& path) {
  // every field through the strict reader: a wrong type or an out-of-range number is a refusal naming the field,
  // never an exception of the JSON library or a float-to-int overflow
  const json j = io::parse_json(core::read_file(path), path);
  io::JsonFields f(j, path);
  f.expect_header("pinch-scene");
  Scene s;
  if (f.has("size")) {
    const auto& z = f.raw("size");
    if (!z.is_array() || z.size() != 2 || !z[0].is_number_integer() || !z[1].is_number_integer())
      f.fail("size", "expected [width, height] in pixels");
    const long w = z[0].get<long>(), h = z[1].get<long>();
    if (w < 1 || h < 1 || w > 8192 || h > 8192) f.fail("size", "1 to 8192 pixels each way");
    s.width = int(w), s.height = int(h);
  }
  const auto view = render::parse_view_direction(f.string_or("view", render::name(s.view)));
  if (!view) f.fail("view", render::expected_view_directions());
  s.view = *view;
  if (f.has("camera")) {
    io::JsonFields c(f.raw("camera"), path, "camera");
    render::Camera cam;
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
  s.inspect = f.has("inspect") ? f.integer("inspect", render::kInspectBest, std::numeric_limits<int>::max()) : s.inspect;
  s.candidates = int(f.has("candidates") ? f.integer("candidates", 0, 1000) : s.candidates);
  s.grid = f.boolean_or("grid", s.grid);
  s.legend = f.boolean_or("legend", s.legend);
  f.string_or("units_note", "");
  f.finish();
  return s;
}

void write_scene(const std::string& path, const Scene& s) {
  json j{{"format", "pinch-scene"}, {"version", 1}, {"units_note", "mm, world frame z up; part frame = world unless in a pile"},
         {"size", {s.width, s.height}}, {"view", render::name(s.view)}, {"background", {s.background.x(), s.background.y(), s.background.z()}},
         {"units", s.units}, {"part_alpha", s.part_alpha}, {"wireframe", s.wireframe}, {"filter", render::name(s.filter)}, {"top_percent", s.top_percent},
         {"colour_by", render::name(s.colour_by)}, {"glyph_size", s.glyph_size}, {"inspect", s.inspect}, {"candidates", s.candidates},
         {"grid", s.grid}, {"legend", s.legend}};
  for (const auto& [k, v] : {std::pair{"part", s.part}, {"skeleton", s.skeleton}, {"grasps", s.grasps}, {"gripper", s.gripper},
                             {"pile", s.pile}, {"pile_grasps", s.pile_grasps}})
    if (!v.empty()) j[k] = std::filesystem::absolute(v).string();
  if (s.camera)
    j["camera"] = {{"eye", {s.camera->eye.x(), s.camera->eye.y(), s.camera->eye.z()}},
                   {"target", {s.camera->target.x(), s.camera->target.y(), s.camera->target.z()}},
                   {"up", {s.camera->up.x(), s.camera->up.y(), s.camera->up.z()}}, {"fov_deg", s.camera->fov_deg}};
  core::write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace pinch::scene
