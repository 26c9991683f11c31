// The online stage in Python: piles, their rating, simulated picks, and scenes rendered to numpy images.
#include <pybind11/stl.h>

#include "arrays.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/error.h"
#include "pinch/core/pile_params.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/pile_file.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "pinch/render/view_options.h"

namespace pinch::python {

namespace {
void bind_pile(py::module_& m) {
  py::class_<core::Pile>(m, "Pile", "A simulated random pile: world frame, z up, ground plane z = 0, mm.")
      .def("__len__", [](const core::Pile& p) { return p.poses.size(); })
      .def_property_readonly("poses", [](py::object self) { return poses_view(self.cast<const core::Pile&>().poses, self); },
                             "N×4×4 world_T_part in the order of addition, a view")
      .def_property_readonly("seed", [](const core::Pile& p) { return p.spec.seed; })
      .def_readonly("max_penetration", &core::Pile::max_penetration, "mm, deepest interpenetration of the true meshes")
      .def("write", [](const core::Pile& p, const std::string& path) { io::write_pile(path, p); }, py::arg("path"));
  m.def("read_pile", &io::read_pile, py::arg("path"));
  m.def("make_pile", [](const geom::Part& part, const core::Skeleton& skeleton, int count, unsigned seed) {
    if (const auto why = core::why_not(core::kPileCount, count)) throw core::InputError("", "count", *why);
    core::PileSpec spec;
    spec.count = count;
    spec.seed = seed;
    py::gil_scoped_release free;
    const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
    core::Pile pile = bin_picking::simulate_pile(model, spec, true);
    pile.part_file = part.file;
    pile.part_sha256 = part.sha256;
    return pile;
  }, py::arg("part"), py::arg("skeleton"), py::arg("count") = core::PileSpec{}.count, py::arg("seed") = core::PileSpec{}.seed,
        "pinch pile: parts dropped one at a time in Bullet onto the ground; the same seed gives the same pile.");
}

py::list options_of(const bin_picking::PileRating& r) {
  py::list out;
  for (const auto& c : r.ranked) {
    py::dict d;
    d["part"] = c.part;
    d["best"] = c.best;
    d["free_grasps"] = c.free_grasps;
    out.append(d);
  }
  return out;
}

void bind_evaluate(py::module_& m) {
  m.def("evaluate", [](const core::Pile& pile, const geom::Part& part, const core::GripperSpec& gripper, const py::array& grasps,
                       int candidates) {
    const std::vector<Eigen::Isometry3d> poses = poses_from(grasps, "grasps");
    bin_picking::EvaluateOptions o;
    o.candidates = candidates;
    py::gil_scoped_release free;
    const collide::SceneCollider scene(part.mesh, pile.poses, gripper, pile.spec.walls);
    const bin_picking::PileRating r = bin_picking::evaluate_pile(scene, pile, poses, o);
    py::gil_scoped_acquire held;
    return options_of(r);
  }, py::arg("pile"), py::arg("part"), py::arg("gripper"), py::arg("grasps"), py::arg("candidates") = bin_picking::EvaluateOptions{}.candidates,
        "pinch evaluate: the valid picking options (dicts of part, best grasp, free grasps), most free grasps first. "
        "grasps: N×4×4 T_part_gripper, best first (a Selection's poses).");
}

void bind_pick(py::module_& m) {
  std::vector<std::string> outcomes(bin_picking::kPickOutcomeNames.begin(), bin_picking::kPickOutcomeNames.end());
  m.attr("PICK_OUTCOMES") = outcomes;
  m.def("pick", [](const core::Pile& pile, const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                   int part_index, const py::array& world_T_gripper, const std::string& engine) {
    if (part_index < 0 || part_index >= static_cast<int>(pile.poses.size()))
      throw core::InputError("", "part_index", "the pile has " + std::to_string(pile.poses.size()) + " parts");
    bin_picking::PickSpec spec;
    if (engine == "mujoco") spec.engine = bin_picking::PickEngine::kMujoco;
    else if (engine != "bullet") throw core::InputError("", "engine", "expected bullet or mujoco");
    const Eigen::Isometry3d T = pose_from(world_T_gripper, "world_T_gripper");
    bin_picking::PickResult r;
    {
      py::gil_scoped_release free;
      const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
      r = bin_picking::simulate_pick(model, pile, part_index, T, gripper, spec);
    }
    py::dict d;
    d["outcome"] = std::string(bin_picking::name(r.outcome));
    d["lifted_mm"] = r.lifted;
    d["hold_slip_mm"] = r.hold_slip;
    d["hold_rotation_deg"] = r.hold_rotation;
    d["grip_width_mm"] = r.grip_width;
    d["mass_kg"] = r.mass;
    return d;
  }, py::arg("pile"), py::arg("part"), py::arg("skeleton"), py::arg("gripper"), py::arg("part_index"), py::arg("world_T_gripper"),
        py::arg("engine") = "bullet",
        "pinch pick: approach, close, lift and hold in Bullet or MuJoCo. world_T_gripper: 4×4, world frame, mm. "
        "Returns the outcome (success, collided_on_approach, slipped, ...) and its figures.");
}

void bind_render(py::module_& m) {
  m.def("render", [](const py::object& part, const py::object& skeleton, const py::object& grasps, const py::object& pile,
                     int width, int height, const std::string& view, const std::string& filter, const std::string& colour_by,
                     double alpha) {
    render::Scene s;
    s.width = width, s.height = height, s.part_alpha = alpha;
    const auto v = render::parse_view_direction(view);
    if (!v || *v == render::ViewDirection::kCamera) throw core::InputError("", "view", "expected iso, top or front");
    s.view = *v;
    const auto f = render::parse_glyph_filter(filter);
    if (!f) throw core::InputError("", "filter", render::expected_glyph_filters());
    s.filter = *f;
    s.colour_by = colour_by;
    render::SceneData data;
    if (!part.is_none()) data.part = part.cast<geom::Part>();
    if (!skeleton.is_none()) data.skeleton = skeleton.cast<core::Skeleton>();
    if (py::isinstance<core::GraspSet>(grasps)) data.database = grasps.cast<core::GraspSet>();
    else if (py::isinstance<io::GraspSelection>(grasps)) data.selection = grasps.cast<io::GraspSelection>();
    else if (!grasps.is_none()) throw core::InputError("", "grasps", "expected a GraspSet or a Selection");
    if (!pile.is_none()) data.pile = pile.cast<core::Pile>();
    if (!data.part && !data.skeleton && !data.database && !data.selection)
      throw core::InputError("", "scene", "nothing to draw: give a part, a skeleton or grasps");
    render::Image image;
    {
      py::gil_scoped_release free;
      const render::DrawList list = render::build_draw_list(s, data);
      auto ctx = render::make_osmesa_context(s.width, s.height);
      render::Renderer renderer(*ctx);
      renderer.draw(list);
      image = renderer.read_pixels();
    }
    py::array_t<std::uint8_t> out({image.height, image.width, 4});
    std::copy(image.rgba.begin(), image.rgba.end(), out.mutable_data());
    return out;
  }, py::arg("part") = py::none(), py::arg("skeleton") = py::none(), py::arg("grasps") = py::none(), py::arg("pile") = py::none(),
        py::arg("width") = 1280, py::arg("height") = 720, py::arg("view") = "iso", py::arg("filter") = "robust",
        py::arg("colour_by") = "Q", py::arg("alpha") = 1.0,
        "pinch render, headless (OSMesa): an H×W×4 uint8 RGBA image, top row first.");
}
}  // namespace

void bind_online(py::module_& m) {
  bind_pile(m);
  bind_evaluate(m);
  bind_pick(m);
  bind_render(m);
}

}  // namespace pinch::python
