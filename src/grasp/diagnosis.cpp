// The fit check and the no-robust explanation.
#include "pinch/grasp/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pinch/core/short_number.h"
#include "pinch/geom/cross_section.h"
#include "pinch/grasp/sampling_grid.h"

namespace pinch::grasp {

namespace {
std::string mm(double v) { return core::short_number(v, 3); }

double scale_to_mm(io::Units u) {
  return u == io::Units::kMetre ? 1000.0 : u == io::Units::kInch ? 25.4 : 1.0;
}

// What a part too big for the gripper, or a skeleton it cannot reach around, shows: nearly every pose infeasible
// for one reason. "" when no reason takes this share of the samples.
constexpr double kMostlyInfeasible = 0.9;
std::string infeasible_clause(const core::GraspSet& set) {
  const std::size_t n = set.samples.size(), collide = set.count(core::GraspStatus::kCollision),
                    wide = set.count(core::GraspStatus::kTooWide);
  const auto share = [n](std::size_t k) { return ": " + std::to_string(k) + " of " + std::to_string(n) + " poses"; };
  if (n > 0 && collide >= kMostlyInfeasible * n)
    return share(collide) + " put the open gripper into the part; a wider gripper, or a skeleton along features its "
                            "fingers reach around";
  if (n > 0 && wide >= kMostlyInfeasible * n)
    return share(wide) + " cut a section wider than the opening; a wider gripper, or a skeleton along thinner features";
  return "";
}
}  // namespace

FitCheck check_fit(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                   const core::Params& params) {
  FitCheck out;
  out.narrowest = std::numeric_limits<double>::infinity();
  const core::GraspRegion region = core::grasp_region(gripper);
  const double reach = core::grasp_region_radius(gripper) + 2.0 * part.report.bounds.diagonal();
  double total = 0;
  for (int i = 0; i < static_cast<int>(skeleton.segments.size()); ++i) total += skeleton.length(i);
  const double step = std::max(params.delta_d, total / kFitPositions);
  std::vector<geom::SectionSegment> section;
  for (int i = 0; i < static_cast<int>(skeleton.segments.size()) && !out.fits; ++i) {
    const SegmentFrame f = segment_frame(skeleton, i);
    for (int k = 0; k < loop_count(f.length, step) && !out.fits; ++k) {
      const double d = k * step;
      const std::vector<int> near = geom::triangles_near(part.mesh, f.origin + d * f.t, reach);
      for (int j = 0; j < 8 && !out.fits; ++j) {
        const Eigen::Isometry3d pose = grasp_pose(f, d, j * M_PI / 8, 0.0);
        section.clear();
        geom::slice_plane(part.mesh, near, pose, section);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& s : section) {
          Eigen::Vector2d a = s.a, b = s.b;
          if (!geom::clip_to_box(a, b, -1e300, 1e300, region.z_min, region.z_max)) continue;
          lo = std::min({lo, a.x(), b.x()});
          hi = std::max({hi, a.x(), b.x()});
        }
        ++out.poses;
        if (hi < lo) continue;  // nothing in the pads' band here
        out.narrowest = std::min(out.narrowest, hi - lo);
        out.fits = hi - lo <= region.x_max - region.x_min;
      }
    }
  }
  if (out.fits || !std::isfinite(out.narrowest)) return out;
  // which other units would make the narrowest section fit
  for (io::Units u : {io::Units::kMillimetre, io::Units::kMetre, io::Units::kInch}) {
    if (u == part.units) continue;
    const double w = out.narrowest * scale_to_mm(u) / scale_to_mm(part.units);
    if (w <= gripper.max_opening && part.report.bounds.size().maxCoeff() * scale_to_mm(u) / scale_to_mm(part.units) >= io::kMinGuessedExtentMm)
      out.advice = std::string("read in ") + io::units_name(u) + " it would be " + mm(w) + " mm wide: --units " +
                   io::units_name(u);
  }
  return out;
}

std::string explain_no_robust(const core::GraspSet& set, const std::array<int, 3>& rho) {
  const auto& s = set.scores;
  if (s.count(core::GraspScores::kRobust) > 0) return "";
  const auto& g = set.grid;
  const int longest = g.n_d.empty() ? 0 : *std::max_element(g.n_d.begin(), g.n_d.end());
  if (longest < rho[0])
    return "0 robust: every segment has fewer than " + std::to_string(rho[0]) + " positions along d (delta_d " +
           mm(g.delta_d) + " mm): lengthen a segment to at least " + mm((rho[0] - 1) * g.delta_d) + " mm or lower delta_d";
  if (g.n_phi < rho[2])
    return "0 robust: only " + std::to_string(g.n_phi) + " values of phi (delta_phi " + mm(g.delta_phi) +
           " rad), fewer than rho's " + std::to_string(rho[2]) + ": lower delta_phi or give a larger --radius";
  if (g.n_theta < rho[1])
    return "0 robust: only " + std::to_string(g.n_theta) + " values of theta, fewer than rho's " + std::to_string(rho[1]);
  if (s.count(core::GraspScores::kStable) == 0) return "0 robust: no grasp is stable (q > 0 nowhere)" + infeasible_clause(set);
  // the best neighbourhood: how many of its samples are feasible and stable
  int best = 0;
  const int hd = rho[0] / 2, ht = rho[1] / 2, hp = rho[2] / 2;
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const core::GridIndex c = set.samples[i].index;
    if (c.i_d - hd < 0 || c.i_d + hd >= g.n_d[c.segment] || c.i_phi - hp < 0 || c.i_phi + hp >= g.n_phi) continue;
    int good = 0;
    for (int dd = -hd; dd <= hd; ++dd)
      for (int dt = -ht; dt <= ht; ++dt)
        for (int dp = -hp; dp <= hp; ++dp) {
          const int it = ((c.i_theta + dt) % g.n_theta + g.n_theta) % g.n_theta;
          const std::size_t j = g.flat({c.segment, c.i_d + dd, it, c.i_phi + dp});
          if (core::is_feasible(set.samples[j].status) && s.q[j] > 0.0) ++good;
        }
    best = std::max(best, good);
  }
  return "0 robust: no grasp has all " + std::to_string(rho[0] * rho[1] * rho[2]) +
         " of its neighbourhood feasible and stable; the best has " + std::to_string(best) + infeasible_clause(set);
}

}  // namespace pinch::grasp
