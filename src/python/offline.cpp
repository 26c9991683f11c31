// The offline stage in Python: parts, skeletons, grippers, generation with progress and cancellation, databases
// and selections.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <nlohmann/json.hpp>

#include "arrays.h"
#include "pinch/core/error.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"

namespace pinch::python {

namespace {
py::object json_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void bind_part(py::module_& m) {
  py::class_<geom::Part>(m, "Part", "A part mesh as Pinch read and repaired it: mm, part frame (the file's axes scaled to mm).")
      .def_readonly("file", &geom::Part::file)
      .def_readonly("sha256", &geom::Part::sha256)
      .def_property_readonly("units", [](const geom::Part& p) { return std::string(io::units_name(p.units)); },
                             "the units the file was read in (mm, m or in)")
      .def_property_readonly("vertices", [](py::object self) { return points_view(self.cast<const geom::Part&>().mesh.vertices, self); },
                             "N×3 float64, mm, part frame (a view: no copy)")
      .def_property_readonly("triangles", [](py::object self) {
        const auto& t = self.cast<const geom::Part&>().mesh.triangles;
        return py::array(py::dtype::of<int>(), {static_cast<py::ssize_t>(t.size()), py::ssize_t{3}},
                         {static_cast<py::ssize_t>(sizeof(Eigen::Vector3i)), static_cast<py::ssize_t>(sizeof(int))},
                         t.empty() ? nullptr : t.data()->data(), self);
      }, "M×3 int32 vertex indices (a view)")
      .def_property_readonly("closed", [](const geom::Part& p) { return p.report.closed; })
      .def_property_readonly("volume", [](const geom::Part& p) { return p.report.volume; }, "mm³ of the solid")
      .def_property_readonly("centre_of_mass", [](const geom::Part& p) { return copied(std::vector<double>(p.report.centre_of_mass.data(), p.report.centre_of_mass.data() + 3)); },
                             "mm, part frame")
      .def_property_readonly("repair", [](const geom::Part& p) { return json_to_python(p.repair.to_json()); }, "what repair did (a dict)")
      .def_readonly("warnings", &geom::Part::warnings)
      .def("__repr__", [](const geom::Part& p) { return "<pinch.Part " + p.file + ", " + std::to_string(p.mesh.triangles.size()) + " triangles>"; });
  m.def("load_part", [](const std::string& path, const std::string& units, double opening) {
    geom::LoadOptions o;
    o.units = io::parse_units(units, "units");
    o.opening_mm = opening;
    py::gil_scoped_release free;
    return geom::load_part(path, o);
  }, py::arg("path"), py::arg("units") = "auto", py::arg("opening") = core::GripperSpec{}.max_opening,
        "Reads, welds and repairs a mesh (STL, OBJ, PLY, OFF, DAE, glTF). units: mm, m, in or auto (guessed so that a gripper "
        "of `opening` mm could hold it). Raises pinch.InputError with the file and the field.");
}

void bind_skeleton(py::module_& m) {
  py::class_<core::Skeleton>(m, "Skeleton", "The wire-frame skeleton S_p: nodes (mm, part frame) and segments (node a to node b).")
      .def(py::init([](const py::array& nodes, const std::vector<std::array<int, 2>>& segments) {
        core::Skeleton s;
        s.nodes = points_from(nodes, "nodes");
        s.segments = segments;
        for (const auto& seg : segments)
          for (int n : seg)
            if (n < 0 || n >= static_cast<int>(s.nodes.size())) throw core::InputError("", "segments", "a segment names a node that is not there");
        return s;
      }), py::arg("nodes"), py::arg("segments"))
      .def_property_readonly("nodes", [](py::object self) { return points_view(self.cast<const core::Skeleton&>().nodes, self); })
      .def_readonly("segments", &core::Skeleton::segments)
      .def_readwrite("part_file", &core::Skeleton::part_file)
      .def("total_length", &core::Skeleton::total_length, "mm");
  m.def("read_skeleton", &io::read_skeleton, py::arg("path"));
  m.def("write_skeleton", &io::write_skeleton, py::arg("path"), py::arg("skeleton"), "Atomic; the skeleton JSON the CLI reads.");
  m.def("suggest_skeleton", [](const geom::Part& part) {
    py::gil_scoped_release free;
    return geom::suggest_skeleton(part).skeleton;
  }, py::arg("part"), "A skeleton from CGAL's mean-curvature flow (or the principal axis of a compact part).");
}

void bind_gripper(py::module_& m) {
  py::class_<core::GripperSpec>(m, "Gripper", "A parallel-jaw gripper in its frame G: x pinching, z approach, mm.")
      .def_readonly("name", &core::GripperSpec::name)
      .def_readonly("max_opening", &core::GripperSpec::max_opening)
      .def_readonly("finger_length", &core::GripperSpec::finger_length)
      .def_readonly("finger_width", &core::GripperSpec::finger_width)
      .def_readonly("pad_length", &core::GripperSpec::pad_length)
      .def_readonly("insertion_depth", &core::GripperSpec::insertion_depth)
      .def_property_readonly("described", [](const core::GripperSpec& g) { return g.meshes != nullptr; }, "read from a maker's description")
      .def("to_json", &io::gripper_to_json);
  m.def("load_gripper", [](const std::string& path) { return describe::read_gripper_file(path); }, py::arg("path"),
        "A Pinch gripper file: the box gripper (version 1) or a hand's URDF/xacro/SDF description (version 2).");
  m.def("box_gripper", [](const py::dict& dims) {
    nlohmann::json j = nlohmann::json::parse(io::gripper_to_json(core::GripperSpec{}));
    for (auto [k, v] : dims) j[k.cast<std::string>()] = nlohmann::json::parse(py::module_::import("json").attr("dumps")(v).cast<std::string>());
    return describe::parse_gripper_file(j.dump(), "<box_gripper>", ".");
  }, py::arg("dims") = py::dict(), "The box gripper, the defaults' dimensions with those given (mm), checked as a file's.");
}

core::Params params_from(const py::object& params) {
  if (params.is_none()) return core::Params{};
  // the keys of a parameters file, checked by its reader; the header is implied
  py::dict d;
  d["format"] = "pinch-params";
  d["version"] = 1;
  for (auto [k, v] : params.cast<py::dict>()) d[k] = v;
  const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
  return io::parse_params(text, "<params>");
}

// generation on its own thread while this one reports progress to Python every 50 ms, the GIL released in between;
// `progress(done, total)` returning False cancels (pinch.Cancelled)
core::GraspSet run_generation(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                              const core::Params& params, const py::object& progress, int threads) {
  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> done{0}, total{0};
  grasp::GenerateOptions options;
  options.threads = threads;
  options.cancel = &cancel;
  options.progress = [&](std::size_t d, std::size_t t) { done = d, total = t; };
  auto job = std::async(std::launch::async, [&] {
    core::GraspSet set = grasp::generate_and_score(part, skeleton, gripper, params, options);
    io::record_inputs(set, io::units_name(part.units), skeleton, gripper, params);
    return set;
  });
  for (;;) {
    std::future_status s;
    {
      py::gil_scoped_release free;
      s = job.wait_for(std::chrono::milliseconds(50));
    }
    if (s == std::future_status::ready) break;
    if (progress.is_none()) continue;
    try {
      const py::object keep = progress(done.load(), total.load());
      if (!keep.is_none() && !keep.cast<bool>()) cancel = true;
    } catch (...) {
      cancel = true;
      py::gil_scoped_release free;
      job.wait();
      throw;
    }
  }
  py::gil_scoped_release free;
  return job.get();
}

void bind_generation(py::module_& m) {
  m.def("generate", [](const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                       const py::object& params, const py::object& progress, int threads) {
    return run_generation(part, skeleton, gripper, params_from(params), progress, threads);
  }, py::arg("part"), py::arg("skeleton"), py::arg("gripper"), py::arg("params") = py::none(), py::arg("progress") = py::none(),
        py::arg("threads") = 0,
        "Samples grasps along the skeleton and scores them (q, r, Q, lambda): pinch generate. params: a dict with the "
        "keys of a parameters file (defaults: Table I). progress(done, total) is called about every 50 ms; returning "
        "False cancels (pinch.Cancelled). The result does not depend on threads.");
}
}  // namespace

void bind_offline(py::module_& m) {
  bind_part(m);
  bind_skeleton(m);
  bind_gripper(m);
  bind_generation(m);
}

}  // namespace pinch::python
