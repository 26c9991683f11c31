// --plan-for-hold on pick and clear: the flag, the planned evaluation options, and how the output files name the plan.
#pragma once
#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/turn_to_down.h"
#include "pinch/core/params.h"
#include "pinch/core/short_number.h"
#include "pinch/geom/part.h"
#include "progress.h"

namespace pinch::cli {

/// bin_picking::kLambdaEnough as the help and the output files write it.
inline std::string lambda_enough_text() { return core::short_number(bin_picking::kLambdaEnough); }
/// How the planner for hold orders the options, as output files record it.
inline std::string planned_for_hold_order() {
  return "options by lambda as the part lies up to " + lambda_enough_text() + ", then by free grasps";
}
/// What else the planner for hold does, as the help and the output files say it.
inline std::string planned_for_hold_checks() {
  return "lift check, reach cone, approach path and closing check; on a part they leave no grasp, the grasps the "
         "ground blocks tried again raised off it (fingertips " + core::short_number(bin_picking::kRaiseClearance) +
         " mm above it), failing that its grasps turned toward straight down by at most " +
         core::short_number(bin_picking::kMostTurnToDown) + " rad, those options last";
}

class PlanFlag {
 public:
  explicit PlanFlag(CLI::App* sub) {
    sub->add_flag("--plan-for-hold", on_,
                  "rank the options by the load resistance lambda of their best free grasp as the part lies (above " +
                      lambda_enough_text() +
                      ", enough, by their free grasps), and pick that grasp; " + planned_for_hold_checks() + " (beyond the paper)");
  }
  /// `base`, planned for hold when the flag is given (the contact patches of `grasps` with Table I's ε are kept here,
  /// so the options stay valid as long as this object); `base` unchanged otherwise.
  bin_picking::EvaluateOptions apply(bin_picking::EvaluateOptions base, const geom::Part& part, const core::GripperSpec& gripper,
                                     const bin_picking::PickSpec& spec, const std::vector<Eigen::Isometry3d>& grasps) {
    if (!on_) return base;
    if (part.mesh.triangles.size() >= kLargePartTriangles)
      announce_step(part.file, "the pinching lines of " + std::to_string(grasps.size()) + " grasps (a cross-section each)");
    loads_.push_back(std::make_unique<bin_picking::GraspLoads>(
        bin_picking::make_grasp_loads(part, gripper, core::Params{}.epsilon, spec, grasps)));
    return bin_picking::planned_for_hold(base, loads_.back().get());
  }
  /// The "plan" entry of the picks and clearing files.
  std::string describe() const { return on_ ? "for hold: " + planned_for_hold_order() + "; " + planned_for_hold_checks() : "the paper's"; }
  /// The contact patches of the set the last apply() planned for, or null without the flag.
  const bin_picking::GraspLoads* loads() const { return loads_.empty() ? nullptr : loads_.back().get(); }

 private:
  bool on_ = false;
  std::vector<std::unique_ptr<bin_picking::GraspLoads>> loads_;
};

}  // namespace pinch::cli
