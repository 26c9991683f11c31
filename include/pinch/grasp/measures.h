// The registry of quality measures: each one's name, unit, what it needs, why it is 0, and how it is computed.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"

namespace pinch::grasp {

/// One measure of a scored grasp set: one value per sample, higher is better. The database stores every measure
/// the set has under /grasps/measures/NAME; `pinch select --by NAME`, `evaluate`, the experiment and the studio's
/// colour-by and filter list the registry.
struct Measure {
  std::string name;          ///< as typed after --by, and the database's dataset name
  std::string unit;          ///< "" when dimensionless
  std::string needs;         ///< what it is computed from
  std::string zero_reasons;  ///< when it is 0
  std::string description;
  /// Fills one value per sample of a set with contacts and q, r, Q; null for those score_grasps computes itself
  /// (q, r, Q, lambda) and for p_hold, which needs the mesh (hold_probability.h).
  std::function<std::vector<double>(const core::GraspSet&, const core::Params&)> compute;
};

/// Every measure in registration order: q, r, Q, lambda, p_hold first.
const std::vector<Measure>& measures();
/// Adds a measure (a file of its own registers it with a static `const bool registered = register_measure(...)`);
/// score_grasps then computes it into GraspScores::columns. A name already taken is refused (returns false).
bool register_measure(Measure m);
const Measure* find_measure(const std::string& name);
/// "q, r, Q, lambda, p_hold" for messages.
std::string measure_names();

}  // namespace pinch::grasp
