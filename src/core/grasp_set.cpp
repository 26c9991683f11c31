// Counting helpers and the stated conventions of a grasp set.
#include "pinch/core/grasp_set.h"

#include <algorithm>
#include <cmath>

#include "pinch/core/error.h"

namespace pinch::core {

const char* const kGraspConventions =
    "units: mm and radians. frames: every pose and contact is in the part frame (the mesh file's axes scaled to mm). "
    "gripper frame G: origin at the grasp point (skeleton point at d), x = pinching direction p (finger 1 at -x, "
    "finger 2 at +x), z = approach direction a (palm to fingertips), y = z cross x; fingertips at z = insertion_depth. "
    "grasps/transforms[i] is the 4x4 homogeneous T_part_gripper (row-major, last row 0 0 0 1). quaternions, where "
    "written, are (w, x, y, z) of T_part_gripper's rotation. sampling: t = segment direction, u0 = world axis least "
    "aligned with t made orthogonal to t, p = cos(theta) u0 + sin(theta) (t x u0), a = cos(phi) (t x p) + sin(phi) t; "
    "d = i_d * delta_d, theta = i_theta * delta_theta, phi = i_phi * delta_phi. contact normals are unit, point into "
    "the part; contacts are band end points reduced to the hull corners of equal-normal groups.";

GridIndex GridShape::index(std::size_t flat_index) const {
  GridIndex g;
  while (g.segment + 1 < static_cast<int>(first.size()) && first[g.segment + 1] <= flat_index) ++g.segment;
  std::size_t r = flat_index - first[g.segment];
  g.i_phi = static_cast<int>(r % n_phi);
  r /= n_phi;
  g.i_theta = static_cast<int>(r % n_theta);
  g.i_d = static_cast<int>(r / n_theta);
  return g;
}

std::size_t GridShape::positions() const {
  std::size_t n = 0;
  for (int k : n_d) n += k;
  return n;
}

const std::vector<double>* GraspScores::values(std::string_view name) const {
  if (name == "q") return &q;
  if (name == "r") return &r;
  if (name == "Q") return &Q;
  if (name == "lambda") return lambda.empty() ? nullptr : &lambda;
  for (const auto& [n, v] : columns)
    if (n == name) return &v;
  return nullptr;
}

std::size_t GraspScores::count(std::uint8_t flag) const {
  std::size_t n = 0;
  for (auto f : flags) n += (f & flag) != 0;
  return n;
}

std::size_t GraspSet::count(GraspStatus s) const {
  std::size_t n = 0;
  for (const auto& g : samples) n += g.status == s;
  return n;
}

std::size_t GraspSet::feasible() const {
  std::size_t n = 0;
  for (const auto& g : samples) n += is_feasible(g.status);
  return n;
}

static std::vector<std::size_t> ranked_by(const GraspSet& set, std::string_view measure) {
  const std::vector<double>* v = set.scores.values(measure);
  if (!v) throw InputError("", "--by", "the database has no measure \"" + std::string(measure) + "\"");
  std::vector<std::size_t> robust;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (set.scores.flags[i] & GraspScores::kRobust) robust.push_back(i);
  std::stable_sort(robust.begin(), robust.end(), [&](std::size_t a, std::size_t b) { return (*v)[a] > (*v)[b]; });
  return robust;
}

std::vector<std::size_t> top_by_measure(const GraspSet& set, std::string_view measure, double percent) {
  std::vector<std::size_t> r = ranked_by(set, measure);
  const std::size_t keep = std::max<std::size_t>(r.empty() ? 0 : 1, static_cast<std::size_t>(std::floor(percent / 100.0 * r.size() + 1e-9)));
  if (r.size() > keep) r.resize(keep);
  return r;
}

std::vector<std::size_t> top_count_by_measure(const GraspSet& set, std::string_view measure, std::size_t count) {
  std::vector<std::size_t> r = ranked_by(set, measure);
  if (r.size() > count) r.resize(count);
  return r;
}

std::vector<std::size_t> top_count_by_quality(const GraspSet& set, std::size_t count) {
  return top_count_by_measure(set, "Q", count);
}

std::vector<std::size_t> top_by_quality(const GraspSet& set, double percent) { return top_by_measure(set, "Q", percent); }

}  // namespace pinch::core
