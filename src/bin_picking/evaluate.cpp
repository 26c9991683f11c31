// Tally of collision-free grasps per candidate, elimination and rating.
#include "pinch/bin_picking/evaluate.h"

#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/turn_to_down.h"

#include <algorithm>
#include <cmath>

namespace pinch::bin_picking {

namespace {
// What eliminates the open gripper at T on `part` under the options' checks, in the paper's order and then the
// extras'. At T the part itself is left out (a grasp of the set is feasible on it) unless `on_itself`: a turned
// grasp was not checked against its own part. On the way in it is not: the gripper passes its overhangs too.
collide::Blocker blocker_at(const collide::SceneCollider& scene, const Eigen::Isometry3d& T, int part, const EvaluateOptions& options,
                            bool on_itself = false) {
  collide::Blocker blocked;
  if (options.reach_cone_deg > 0.0) {
    const double down = -T.linear().col(2).z();  // cosine between a and straight down
    if (down < std::cos(options.reach_cone_deg * M_PI / 180.0)) blocked.kind = collide::Blocker::Kind::kUnreachable;
  }
  if (blocked.free()) blocked = scene.blocker(T, on_itself ? -1 : part);
  for (double back = 5.0; blocked.free() && back <= options.approach_path + 1e-9; back += 5.0)
    blocked = scene.blocker(T * Eigen::Translation3d(0, 0, -back), -1);
  if (blocked.free() && options.closing_check) blocked = scene.closing_blocker(T, part);
  return blocked;
}

// Grasp g moved from its sampled pose to world_T_gripper: free there (its own part included) with contacts on both
// fingers, it joins the candidate's free grasps with that pose and its λ there, found again from the mesh.
void join_moved(const collide::SceneCollider& scene, const core::Pile& pile, const Eigen::Isometry3d& world_T_gripper, int g,
                const EvaluateOptions& options, CandidateRating& c, bool raised) {
  if (!blocker_at(scene, world_T_gripper, c.part, options, true).free()) return;
  const Eigen::Isometry3d& P = pile.poses[c.part];
  const Eigen::Isometry3d part_T_gripper = P.inverse() * world_T_gripper;
  const grasp::PinchLine line = options.loads->line_at(part_T_gripper);
  if (!line.valid) return;
  c.blocked_by[g] = {};
  c.free_grasps.push_back(g);
  c.turned.emplace_back(g, part_T_gripper);
  if (raised) c.raised.push_back(g);
  c.free_lambda.push_back(options.loads->in_pile(line, P.linear()).lambda);
}

// Grasp g, eliminated as sampled, turned toward straight down: free there with contacts on both fingers, it joins
// the candidate's free grasps with its turned pose and λ.
void try_turned(const collide::SceneCollider& scene, const core::Pile& pile, const Eigen::Isometry3d& grasp, int g,
                const EvaluateOptions& options, CandidateRating& c) {
  const GraspLoads& loads = *options.loads;
  if (!loads.lines[g].valid) return;
  const Eigen::Isometry3d& P = pile.poses[c.part];
  const Eigen::Isometry3d T = P * grasp;
  const Eigen::Isometry3d turned = turned_toward_down(T, P * loads.lines[g].origin, options.turn_to_down);
  if (!turned.isApprox(T, 0.0)) join_moved(scene, pile, turned, g, options, c, false);
}

// Grasp g, which the ground blocks as sampled, moved back along its approach just far enough that its lowest point
// clears the ground by kRaiseClearance: free there, with contacts on both fingers (they now press nearer the
// fingertips), it joins the candidate's free grasps with its raised pose and λ. A grasp whose approach is near
// horizontal, or that would have to move further than its pads are long, is not raised.
void try_raised(const collide::SceneCollider& scene, const core::Pile& pile, const Eigen::Isometry3d& grasp, int g,
                const EvaluateOptions& options, CandidateRating& c) {
  const GraspLoads& loads = *options.loads;
  if (c.blocked_by[g].kind != collide::Blocker::Kind::kGround) return;
  const Eigen::Isometry3d& P = pile.poses[c.part];
  const Eigen::Isometry3d T = P * grasp;
  const double down = -T.linear().col(2).z();  // how much of a move back along -a is upward
  if (down < std::cos(kPlanReachCone * M_PI / 180.0)) return;
  const double rise = kRaiseClearance - scene.lowest_point(T);
  const double back = std::ceil(rise / down / kRaiseStep) * kRaiseStep;
  const core::GraspRegion region = core::grasp_region(loads.gripper);
  if (!(back > 0.0) || back > region.z_max - region.z_min) return;
  join_moved(scene, pile, T * Eigen::Translation3d(0, 0, -back), g, options, c, true);
}
}  // namespace

PileRating evaluate_pile(const collide::SceneCollider& scene, const core::Pile& pile,
                         const std::vector<Eigen::Isometry3d>& grasps, const EvaluateOptions& options) {
  PileRating out;
  const int n = static_cast<int>(pile.poses.size());
  const bool turn = options.turn_to_down > 0.0 && options.loads;
  for (int part = std::max(0, n - options.candidates); part < n; ++part) {
    CandidateRating c;
    c.part = part;
    c.blocked_by.resize(grasps.size());
    for (std::size_t g = 0; g < grasps.size(); ++g) {
      c.blocked_by[g] = blocker_at(scene, pile.poses[part] * grasps[g], part, options);
      if (!c.blocked_by[g].free()) continue;
      c.free_grasps.push_back(static_cast<int>(g));
      if (options.loads) c.free_lambda.push_back(options.loads->in_pile(g, pile.poses[part].linear()).lambda);
    }
    // raised first, where no grasp is free as sampled: it keeps the sampled approach and pinching axis, and only
    // slides the pads along the part
    if (options.raise_off_ground && options.loads && c.free_grasps.empty())
      for (std::size_t g = 0; g < grasps.size(); ++g) try_raised(scene, pile, grasps[g], static_cast<int>(g), options, c);
    // turned only where none is free as sampled or raised: a turn that levels the pinching axis also tilts the pads
    // against a flat part's faces, and on the CAD con-rod such grasps turned out in MuJoCo where sampled ones held
    for (std::size_t g = 0; turn && c.free_grasps.empty() && g < grasps.size(); ++g)
      try_turned(scene, pile, grasps[g], static_cast<int>(g), options, c);
    c.best = c.free_grasps.empty() ? -1 : c.free_grasps.front();
    for (std::size_t k = 0; k < c.free_lambda.size(); ++k)
      if (c.free_lambda[k] > c.lambda) c.lambda = c.free_lambda[k], c.best = c.free_grasps[k];
    if (options.lift_check > 0.0) {
      c.pinned = !scene.lift_blocker(part, options.lift_check).free();
    }
    out.all.push_back(c);
  }
  for (const auto& c : out.all)
    if (!c.free_grasps.empty()) (options.lift_check > 0.0 && c.pinned ? out.pinned : out.ranked).push_back(c);
  rank_options(out.ranked, options.loads ? options.order : OptionOrder::kMostFreeGrasps);
  rank_options(out.pinned, options.loads ? options.order : OptionOrder::kMostFreeGrasps);
  return out;
}

namespace {
auto turned_entry(const std::vector<std::pair<int, Eigen::Isometry3d>>& turned, int g) {
  const auto it = std::lower_bound(turned.begin(), turned.end(), g, [](const auto& t, int k) { return t.first < k; });
  return it != turned.end() && it->first == g ? it : turned.end();
}
}  // namespace

Eigen::Isometry3d CandidateRating::part_T_gripper(int g, const std::vector<Eigen::Isometry3d>& grasps) const {
  const auto it = turned_entry(turned, g);
  return it != turned.end() ? it->second : grasps[g];
}

bool CandidateRating::is_turned(int g) const { return turned_entry(turned, g) != turned.end(); }

bool CandidateRating::is_raised(int g) const { return std::binary_search(raised.begin(), raised.end(), g); }

std::vector<int> CandidateRating::best_first() const {
  std::vector<int> out = free_grasps;
  std::stable_partition(out.begin(), out.end(), [this](int g) { return g == best; });
  return out;
}

double CandidateRating::lambda_of(int g) const {
  const auto it = std::find(free_grasps.begin(), free_grasps.end(), g);
  const std::size_t i = static_cast<std::size_t>(it - free_grasps.begin());
  return i < free_lambda.size() ? free_lambda[i] : -1.0;
}

EvaluateOptions planned_for_hold(EvaluateOptions base, const GraspLoads* loads, double lift_check, double reach_cone_deg,
                                 double approach_path) {
  base.loads = loads;
  base.order = OptionOrder::kLoadResistance;
  base.lift_check = lift_check;
  base.reach_cone_deg = reach_cone_deg;
  base.approach_path = approach_path;
  base.closing_check = true;
  base.turn_to_down = kMostTurnToDown;
  base.raise_off_ground = true;
  return base;
}

void rank_options(std::vector<CandidateRating>& options, OptionOrder order) {
  const bool by_load = order == OptionOrder::kLoadResistance;
  std::stable_sort(options.begin(), options.end(), [by_load](const CandidateRating& a, const CandidateRating& b) {
    if (a.turned.empty() != b.turned.empty()) return a.turned.empty();  // options of grasps as sampled first
    const double la = std::min(a.lambda, kLambdaEnough), lb = std::min(b.lambda, kLambdaEnough);
    if (by_load && la != lb) return la > lb;
    return a.free_grasps.size() != b.free_grasps.size() ? a.free_grasps.size() > b.free_grasps.size() : a.part > b.part;
  });
}

core::PileOptions rate_for_display(const core::Mesh& part, const core::Pile& pile, const core::GripperSpec& gripper,
                                   const std::vector<Eigen::Isometry3d>& grasps, int candidates) {
  const collide::SceneCollider scene(part, pile.poses, gripper, pile.spec.walls);
  EvaluateOptions eo;
  eo.candidates = candidates;
  return shown_options(evaluate_pile(scene, pile, grasps, eo), pile, grasps);
}

core::PileOptions shown_options(const PileRating& rating, const core::Pile& pile, const std::vector<Eigen::Isometry3d>& grasps) {
  core::PileOptions shown;
  shown.rank.assign(pile.poses.size(), 0);
  for (const auto& c : rating.all) shown.rank[c.part] = -1;
  for (std::size_t k = 0; k < rating.ranked.size(); ++k) shown.rank[rating.ranked[k].part] = static_cast<int>(k) + 1;
  if (!rating.ranked.empty() && rating.ranked[0].best >= 0)
    shown.first_gripper = pile.poses[rating.ranked[0].part] * rating.ranked[0].part_T_gripper(rating.ranked[0].best, grasps);
  return shown;
}

}  // namespace pinch::bin_picking
