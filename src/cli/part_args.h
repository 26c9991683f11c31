// The options every verb that loads a part shares: units, repair on or off, and the alpha wrap's size.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "pinch/geom/part.h"

namespace pinch::cli {

struct PartArgs {
  std::string units = "auto";
  bool no_repair = false;
  double wrap_alpha = 0.0, wrap_offset = 0.0;
  /// The load options these arguments give; `opening_mm` is the gripper's, the cue for guessing units.
  geom::LoadOptions options(double opening_mm = core::GripperSpec{}.max_opening) const;
  geom::Part load(const std::string& path, double opening_mm = core::GripperSpec{}.max_opening) const;
  /// For the online verbs (pile, experiments), whose outputs record no repair: self-intersections not counted.
  geom::Part load_online(const std::string& path, double opening_mm = core::GripperSpec{}.max_opening) const;
  /// The part another file (`recorder`, a `kind` such as "pile") was made of, refused with that file's `field` when
  /// the part no longer has the SHA-256 it recorded (an empty record is not checked). Loaded as load_online does.
  geom::Part load_recorded(const std::string& path, const std::string& sha256, const std::string& recorder,
                           const std::string& field, const std::string& kind,
                           double opening_mm = core::GripperSpec{}.max_opening) const;
};

/// `part`, once the step that builds its pile model (convex pieces, the part's tree) is named when it is large.
const geom::Part& announce_pile_model(const geom::Part& part);

/// Adds --units, --no-repair, --wrap-alpha and --wrap-offset to `sub`.
void add_part_args(CLI::App* sub, PartArgs& args);

}  // namespace pinch::cli
