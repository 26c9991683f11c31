// Clearing a bin (beyond the paper): the best option picked again and again, the pile settling after each pick.
#pragma once
#include <array>
#include <functional>
#include <set>
#include <utility>
#include <string_view>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pick.h"

namespace pinch::bin_picking {

struct ClearSpec {
  EvaluateOptions evaluate;       ///< how each try's options are rated (candidates: the last K parts still there)
  PickSpec pick;
  int max_failures_in_a_row = 5;  ///< a cell would call for help after this many failed picks in a row
  int max_attempts = 0;           ///< picks at most; 0: twice the pile's parts
};

enum class ClearStop { kEmpty, kNoOption, kFailuresInARow, kAttemptLimit };
inline constexpr std::array<std::string_view, 4> kClearStopNames{"empty", "no_option", "failures_in_a_row", "attempt_limit"};
inline std::string_view name(ClearStop s) { return kClearStopNames[static_cast<int>(s)]; }

struct ClearAttempt {
  int part = 0;   ///< index in the original pile
  int grasp = 0;  ///< index into the grasp set
  int left = 0;   ///< parts in the bin before this pick
  PickOutcome outcome = PickOutcome::kSuccess;
  bool pinned = false;  ///< no option passed the lift check: the part was picked from under a neighbour
  double lambda = -1.0; ///< planned for hold: λ of the grasp for the part as it lay (-1: not computed)
  bool turned = false;  ///< the grasp was turned toward straight down (EvaluateOptions::turn_to_down)
  bool raised = false;  ///< the grasp was raised off the ground (EvaluateOptions::raise_off_ground)
};

struct ClearResult {
  int parts = 0, cleared = 0;
  ClearStop stop = ClearStop::kEmpty;
  std::vector<ClearAttempt> attempts;
  std::array<int, kPickOutcomeNames.size()> outcomes{};  ///< attempts by outcome
  std::vector<Eigen::Isometry3d> left;                   ///< world_T_part of the parts left, at rest, in pile order
  std::vector<int> left_index;                           ///< their indices in the original pile
  double cleared_share() const { return parts ? double(cleared) / parts : 0.0; }
};

/// A pick planned for the bin as it is: the part (the bin's index), the grasp (the set's index) and the gripper's
/// world pose; part -1: no option. `pinned`: only a candidate that fails the lift check was left.
struct PlannedPick {
  int part = -1, grasp = -1;
  bool pinned = false;
  Eigen::Isometry3d world_T_gripper = Eigen::Isometry3d::Identity();
  double lambda = -1.0;  ///< planned for hold: λ of the grasp for the part as it lies (-1: not computed)
  bool moved = false;    ///< the grasp is picked moved from its sampled pose: turned toward straight down, or raised
  bool raised = false;   ///< of those, raised off the ground (EvaluateOptions::raise_off_ground)
};
/// What a clearing has tried: the (original part, grasp) picks that failed, never tried again, and the original
/// parts that failed since the last success, tried only when no other part has an untried grasp (tried again at
/// once, in much the same pose, a part mostly fails again and ends the clearing).
struct ClearHistory {
  std::set<std::pair<int, int>> failed;
  std::set<int> failed_parts;
};
/// Plans the next pick in `bin`, whose parts are `original`'s of the first pile, by the history's rules. The
/// default plans on the true poses (below); a sensed cell plans on estimates.
using ClearPlanner = std::function<PlannedPick(const core::Pile& bin, const std::vector<int>& original, const ClearHistory& history)>;

/// Where an option's grasp g would be picked: the bin's part (-1: none) and the gripper's world pose.
using PlacePick = std::function<std::pair<int, Eigen::Isometry3d>(const CandidateRating& option, int grasp)>;
/// The history's choice from a rating: the first valid option's first grasp (best first) not failed on its part,
/// the options whose part failed since the last success after all others; with none, the same among the options
/// the lift check pins, the pick then marked pinned: a cell that stops picks nothing, and a pinned part often comes
/// out from under a light neighbour or shifts the pile so that the next rating finds an option.
PlannedPick first_untried(const PileRating& rating, const std::vector<int>& original, const ClearHistory& history,
                          const PlacePick& place);

/// Picks `pile` empty with `grasps` (T_part_gripper, best first): each time the first valid option's first free
/// grasp that has not failed on that part before (with a lift check and no option passing it, the best pinned one);
/// a success takes the part out, and after every pick the pile is left to come to rest. Stops when the bin is
/// empty, no option is left, or at the spec's limits. `surface` is the part's
/// surface for the gripper's checks (as in evaluate_pile). `planner`, when given, chooses each pick instead.
/// Deterministic.
ClearResult clear_bin(const PileModel& model, const collide::PartModel& surface, const core::Pile& pile,
                      const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper, const ClearSpec& spec,
                      const ClearPlanner& planner = {});

}  // namespace pinch::bin_picking
