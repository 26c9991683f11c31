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
  explicit PhysicsFlags(CLI::App* sub);
  /// The spec the flags give; throws core::InputError naming the flag outside its limits.
  bin_picking::PickSpec spec() const;

 private:
  std::vector<double> values_;
};

}  // namespace pinch::cli
