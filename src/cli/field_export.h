// From a grasp database to what the field's formats are written from (io::FieldExport): the grasps chosen, best
// first, with their jaw widths, scores and success, and the hand's base link, TCP and joints from the recorded gripper.
#pragma once
#include <string>

#include "pinch/core/grasp_set.h"
#include "pinch/io/field_formats.h"

namespace pinch::cli {

struct FieldExportOptions {
  std::string score = "Q";              ///< the measure written as each format's score or quality
  std::string success_measure = "lambda";  ///< success: this measure at or above the threshold
  double success_threshold = 1.0;
  std::size_t limit = 0;                ///< the best this many grasps by the score; 0: every grasp with contacts
};

/// Throws core::InputError naming the database and the field when a measure is missing or the gripper unreadable.
io::FieldExport field_export(const core::GraspSet& set, const std::string& database, const FieldExportOptions& o);

}  // namespace pinch::cli
