// pinch experiment --picks: the pick experiment's run, table, CSVs and JSON (beyond the paper).
#pragma once
#include <string>

#include "pinch/bin_picking/pick_experiment.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/nominal_file.h"

namespace pinch::cli {

struct PickExperimentArgs {
  bin_picking::PickExperimentSpec spec;
  std::string grasps_path, nominal_path, predict_path, csv, trials_csv;
  bool json = false;
};

/// Runs it on `part` with {G} = `set`, {N} = `nominal` and the prediction set `predict`, prints the table (or JSON)
/// and writes the CSVs.
void run_pick_experiment_verb(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                              const io::GraspSelection& set, const std::vector<io::NominalGraspEntry>& nominal,
                              const io::GraspSelection& predict, const PickExperimentArgs& args);

}  // namespace pinch::cli
