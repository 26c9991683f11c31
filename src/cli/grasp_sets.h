// What the pile verbs share: the grasp poses of a set or {N}, the gripper a set was made with, a rating as JSON.
#pragma once
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/core/gripper.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/nominal_file.h"
#include "pinch/geom/part.h"
#include "pinch/core/pile.h"
#include "part_args.h"

namespace pinch::cli {

double seconds_since(std::chrono::steady_clock::time_point t0);
/// T_part_gripper of each grasp, in the set's order (best first)
std::vector<Eigen::Isometry3d> poses_of(const io::GraspSelection& s);
std::vector<Eigen::Isometry3d> poses_of(const std::vector<io::NominalGraspEntry>& n);
/// The gripper recorded in the set at `path`, or the file `override_path` names when given.
core::GripperSpec gripper_of(const io::GraspSelection& s, const std::string& path, const std::string& override_path);
/// A pile with the grasp set it is rated with, the set's gripper (or the override) and the pile's part, checked to be
/// the file the pile was made of.
struct RatedPileInputs {
  core::Pile pile;
  io::GraspSelection set;
  core::GripperSpec gripper;
  geom::Part part;
};
RatedPileInputs load_rated_pile_inputs(const std::string& pile_path, const std::string& grasps_path,
                                       const std::string& gripper_override, const PartArgs& part_args);
/// Why the grasps of every candidate were blocked, summed over the candidates (the blame for each rejection).
nlohmann::json blame_json(const bin_picking::PileRating& r);
/// The ranked candidates with their free grasps; `names` are the grasps' names, by index.
nlohmann::json rating_json(const bin_picking::PileRating& r, const std::vector<std::string>& names);

}  // namespace pinch::cli
