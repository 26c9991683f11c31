// The studio's session file (pinch-session, version 1): read strictly, so a bad or hand-edited session is refused
// with its field named before anything of the open session is replaced.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"
#include "pinch/io/nominal_file.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"

namespace pinch::studio {

struct SessionFile {
  std::string part_file, part_units = "auto";  ///< part.file as written (absolute), part.units
  core::Skeleton skeleton;                     ///< part frame, mm
  core::GripperSpec gripper;
  core::Params params;
  std::vector<io::NominalGraspEntry> nominal;  ///< part frame, mm
  /// The display settings a session keeps: only the fields scene::read_display_fields reads are set (the rest of
  /// the scene follows from the part and the grasps).
  std::optional<render::Scene> view;
  std::string database;                        ///< the grasp database beside the session file, if saved with one
};

/// Parses a session's text; `file` names it in errors. Throws InputError(file, field, why).
SessionFile parse_session(const std::string& text, const std::string& file);

}  // namespace pinch::studio
