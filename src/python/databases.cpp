// Grasp databases and selections in Python: poses, contacts and every measure as numpy arrays.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "arrays.h"
#include "pinch/core/error.h"
#include "pinch/grasp/measures.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/geom/part.h"
#include "pinch/sensing/pose_estimation.h"

namespace pinch::python {

namespace {
// the contacts of each sample, padded with NaN to the most any sample has: N×K×3, point or normal
py::array contacts_of(const core::GraspSet& set, bool normals) {
  std::size_t k = 0;
  for (const auto& g : set.samples) k = std::max<std::size_t>(k, g.contact_count);
  py::array_t<double> a({set.samples.size(), k, std::size_t{3}});
  double* out = a.mutable_data();
  std::fill(out, out + a.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    for (std::uint32_t c = 0; c < set.samples[i].contact_count; ++c) {
      const auto& contact = set.contacts[set.samples[i].contact_begin + c];
      const Eigen::Vector3d& v = normals ? contact.normal : contact.point;
      for (int d = 0; d < 3; ++d) out[(i * k + c) * 3 + d] = v[d];
    }
  return a;
}

py::array measure_view(py::object self, const std::string& name) {
  const auto& set = self.cast<const core::GraspSet&>();
  const std::vector<double>* v = set.scores.values(name);
  if (!v) throw core::InputError("", name, "the set has no such measure (it has those of " + grasp::measure_names() + " that were computed)");
  return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(v->size())}, {static_cast<py::ssize_t>(sizeof(double))}, v->data(), self);
}

void bind_database(py::module_& m) {
  py::class_<core::GraspSet>(m, "GraspSet", "A grasp database: every sample of the grid with its pose, contacts and measures.")
      .def("__len__", [](const core::GraspSet& s) { return s.samples.size(); })
      .def_property_readonly("poses", [](py::object self) {
        return poses_view(self.cast<const core::GraspSet&>().samples, &core::GraspSample::pose, self);
      }, "N×4×4 T_part_gripper (part frame, mm; G: x pinching, z approach, origin the grasp point), a view")
      .def_property_readonly("status", [](const core::GraspSet& s) {
        std::vector<std::string> v;
        for (const auto& g : s.samples) v.emplace_back(core::to_string(g.status));
        return v;
      }, "per sample: contacts, collision, too_wide, empty or one_sided")
      .def_property_readonly("contact_points", [](const core::GraspSet& s) { return contacts_of(s, false); }, "N×K×3 mm, NaN-padded")
      .def_property_readonly("contact_normals", [](const core::GraspSet& s) { return contacts_of(s, true); }, "N×K×3, NaN-padded")
      .def_property_readonly("q", [](py::object self) { return measure_view(self, "q"); }, "Ferrari-Canny epsilon (N)")
      .def_property_readonly("r", [](py::object self) { return measure_view(self, "r"); }, "robustness 1/sigma (N)")
      .def_property_readonly("Q", [](py::object self) { return measure_view(self, "Q"); }, "q^alpha r, normalised (N)")
      .def_property_readonly("lambda_", [](py::object self) { return measure_view(self, "lambda"); }, "load resistance straight down (N)")
      .def("measure", &measure_view, py::arg("name"), "any measure of the registry the set has, by name (N)")
      .def_property_readonly("robust", [](const core::GraspSet& s) {
        std::vector<bool> v;
        for (auto f : s.scores.flags) v.push_back(f & core::GraspScores::kRobust);
        return v;
      })
      .def_readonly("part_file", &core::GraspSet::part_file)
      .def("write", [](const core::GraspSet& s, const std::string& path) { io::write_grasp_db(path, s); }, py::arg("path"),
           "The HDF5 grasp database pinch generate writes (atomic).");
  m.def("read_database", &io::read_grasp_db, py::arg("path"));
}

void bind_selection(py::module_& m) {
  py::class_<io::GraspSelection>(m, "Selection", "The online set {G}: the top grasps, best first.")
      .def("__len__", [](const io::GraspSelection& s) { return s.grasps.size(); })
      .def_property_readonly("poses", [](py::object self) {
        return poses_view(self.cast<const io::GraspSelection&>().grasps, &io::SelectedGrasp::pose, self);
      }, "N×4×4 T_part_gripper, mm, a view")
      .def_property_readonly("Q", [](const io::GraspSelection& s) {
        std::vector<double> v;
        for (const auto& g : s.grasps) v.push_back(g.Q);
        return copied(v);
      })
      .def_readonly("rule", &io::GraspSelection::rule)
      .def("write", [](const io::GraspSelection& s, const std::string& path) { io::write_grasp_selection(path, s); }, py::arg("path"));
  m.def("read_selection", &io::read_grasp_selection, py::arg("path"));
  m.def("select", [](const core::GraspSet& set, double top_percent, const std::string& by, const std::string& database,
                     const geom::Part* symmetric_part) {
    if (!set.scores.present()) throw core::InputError(database, "quality", "the set has no quality scores");
    if (!(top_percent > 0 && top_percent <= 100)) throw core::InputError("", "top_percent", "expected 0 < share <= 100");
    if (symmetric_part && !set.part_sha256.empty() && symmetric_part->sha256 != set.part_sha256)
      throw core::InputError(symmetric_part->file, "symmetric_part", "not the part the set was generated from (its SHA-256 differs)");
    const std::vector<std::size_t> chosen = core::top_by_measure(set, by, top_percent);
    char rule[128];
    std::snprintf(rule, sizeof rule, "top %g%% of %zu robust grasps by %s", top_percent, set.scores.count(core::GraspScores::kRobust), by.c_str());
    io::GraspSelection selection = io::make_selection(set, chosen, database, rule);
    if (symmetric_part) core::close_under_symmetries(selection, sensing::part_symmetries(symmetric_part->mesh));
    return selection;
  }, py::arg("set"), py::arg("top_percent") = 10.0, py::arg("by") = "Q", py::arg("database") = "", py::arg("symmetric_part") = nullptr,
        "pinch select --top P% [--symmetric]: the top share of the robust grasps by a measure; `database` names the file the set was "
        "read from; with `symmetric_part` (the part it was generated from) each grasp is followed by its images under the part's "
        "turns onto itself.");
}
}  // namespace

void bind_databases(py::module_& m) {
  bind_database(m);
  bind_selection(m);
}

}  // namespace pinch::python
