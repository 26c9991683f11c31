// The pick's physical parameters as flags of a verb (pick, clear, experiment --picks), from the pick parameter table.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>
#include <vector>

#include "pinch/bin_picking/pick.h"

namespace pinch::cli {

class PhysicsFlags {
 public:
  /// Adds a flag for each table row that has one, defaults from PickSpec.
  /// --engine takes bullet or mujoco, and with `allow_both` also both.
  explicit PhysicsFlags(CLI::App* sub, bool allow_both = false);
  /// The spec the flags give; throws core::InputError naming the flag outside its limits.
  bin_picking::PickSpec spec() const;
  /// --engine both: each pick is made in both engines.
  bool both() const { return engine_ == "both"; }

 private:
  std::vector<double> values_;
  std::string engine_ = "bullet";
};

}  // namespace pinch::cli
