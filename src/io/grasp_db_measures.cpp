// The database's measures beyond q, r and Q (layout version 2): λ, its binding limit and the load it was computed
// for, and every further column of the measure registry, by name.
#include "grasp_db_measures.h"

#include <cmath>

namespace pinch::io {

namespace {
constexpr const char* kGroup = "/grasps/measures";
constexpr const char* kLoadConvention =
    "lambda: the largest multiple of the load m (g + lift_acceleration) along gravity, at the centre of mass, that "
    "the grasp holds; offline gravity points along the approach a (a straight-down pick). Soft pads: each finger "
    "presses with N <= grip_force along the pinching axis at the centroid of its contacts; per pad |tangential| <= "
    "mu N, |torsion| <= (2/3) mu N pad_radius (a uniformly pressed disc), |moment across the axis| <= N pad_radius; "
    "the limits independent; moments about the midpoint of the two centroids. SI: N, kg, m/s^2; lengths mm.";
}  // namespace

void write_measures(h5::Writer& w, const core::GraspSet& set) {
  const core::GraspScores& sc = set.scores;
  const std::size_t n = set.samples.size();
  w.dataset("/inputs/volume", H5T_NATIVE_DOUBLE, {1}, &set.volume);
  w.dataset("/inputs/pad_radius", H5T_NATIVE_DOUBLE, {1}, &set.pad_radius);
  if (sc.lambda.size() != n) return;
  w.group(kGroup);
  w.attr_string(kGroup, "load_convention", kLoadConvention);
  for (const auto& [name, value] : {std::pair{"density", sc.density}, {"grip_force", sc.grip_force},
                                    {"lift_acceleration", sc.lift_acceleration}, {"pad_radius", sc.pad_radius},
                                    {"mass", sc.mass}})
    w.attr_double(kGroup, name, value);
  w.dataset("/grasps/measures/lambda", H5T_NATIVE_DOUBLE, {n}, sc.lambda.data());
  w.dataset("/grasps/measures/binding", H5T_NATIVE_UINT8, {n}, sc.binding.data());
  w.attr_string("/grasps/measures/binding", "names",
                "0 none, 1 friction_cone, 2 torsion, 3 pad_tilt, 4 grip_force, 5 unloaded");
  std::string names;
  for (const auto& [name, values] : sc.columns) {
    if (values.size() != n) continue;
    w.dataset(std::string(kGroup) + "/" + name, H5T_NATIVE_DOUBLE, {n}, values.data());
    names += (names.empty() ? "" : ",") + name;
  }
  w.attr_string(kGroup, "columns", names);
}

void read_measures(const h5::Reader& r, hid_t file, long version, core::GraspSet& set) {
  if (version < 2) return;  // version 1: no λ; its sets read as before
  const std::size_t n = set.samples.size();
  for (const auto& [name, out] : {std::pair{"/inputs/volume", &set.volume}, {"/inputs/pad_radius", &set.pad_radius}}) {
    if (r.dims(name, 1, 1)[0] != 1) r.fail(name, "expected 1 value");
    r.read(name, H5T_NATIVE_DOUBLE, out);
    if (!std::isfinite(*out) || *out < 0) r.fail(name, "not a finite non-negative number");
  }
  if (H5Lexists(file, kGroup, H5P_DEFAULT) <= 0) return;
  core::GraspScores& sc = set.scores;
  for (const auto& [name, out] : {std::pair{"density", &sc.density}, {"grip_force", &sc.grip_force},
                                  {"lift_acceleration", &sc.lift_acceleration}, {"pad_radius", &sc.pad_radius},
                                  {"mass", &sc.mass}}) {
    *out = r.attr_double(kGroup, name);
    if (!std::isfinite(*out) || *out < 0) r.fail(std::string(kGroup) + "/@" + name, "not a finite non-negative number");
  }
  auto column = [&](const std::string& name, hid_t type, void* out) {
    const auto d = r.dims(name, 1, n);
    if (d[0] != n) r.fail(name, "wrong shape");
    r.read(name, type, out);
  };
  sc.lambda.resize(n);
  sc.binding.resize(n);
  column("/grasps/measures/lambda", H5T_NATIVE_DOUBLE, sc.lambda.data());
  column("/grasps/measures/binding", H5T_NATIVE_UINT8, sc.binding.data());
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(sc.lambda[i]) || sc.lambda[i] < 0 || sc.binding[i] > 5)
      r.fail("/grasps/measures/lambda[" + std::to_string(i) + "]", "lambda or binding out of range");
  const std::string names = r.attr_string(kGroup, "columns");
  for (std::size_t at = 0; at < names.size();) {
    const std::size_t comma = std::min(names.find(',', at), names.size());
    const std::string name = names.substr(at, comma - at);
    at = comma + 1;
    if (name.empty() || name.find('/') != std::string::npos) r.fail(std::string(kGroup) + "/@columns", "a column name is empty or has a /");
    std::vector<double> v(n);
    column(std::string(kGroup) + "/" + name, H5T_NATIVE_DOUBLE, v.data());
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) r.fail(std::string(kGroup) + "/" + name + "[" + std::to_string(i) + "]", "not finite");
    sc.columns.emplace_back(name, std::move(v));
  }
}

}  // namespace pinch::io
