// The options of the verbs that work from a depth camera (--sensed CAMERA.json, --noise, --sensor-seed), the
// sensing they run, and the JSON they report.
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "pinch/sensing/sensed_pile.h"
#include "pinch/sensing/sensed_rating.h"

namespace pinch::cli {

struct SensingArgs {
  std::string camera;  ///< empty: not sensed
  std::string noise = "none";
  unsigned seed = 1;
  bool on() const { return !camera.empty(); }
  /// The camera file read and checked against the pile's bin, and the noise model. Throws InputError.
  sensing::DepthCamera read_camera(const core::Pile& pile) const;
  sensing::SensingOptions options() const;
};

/// Adds --sensed (or a required --camera when `required`), --noise and --sensor-seed.
void add_sensing_args(CLI::App* sub, SensingArgs& args, bool required = false);

/// Every parameter the sensing used: the conditioning, the estimation's thresholds, the scoring's and the planning's.
nlohmann::json sensing_parameters_json(const SensingArgs& args);
/// The estimates and their score against the true pile: poses (world frame, w x y z), fitness, the true part
/// each names and its error; the visible parts, recall, the parameters and timings.
nlohmann::json sensed_json(const sensing::SensedPile& s, const SensingArgs& args, const sensing::DepthCamera& camera);
/// "no part visible: ..." when the camera found no part (nothing above the bin's floor, or nothing it could
/// match), else empty.
std::string no_part_visible(const sensing::SensedPile& s);
/// The sensed rating's comparison with the truth: τ, the first option, and what its gripper hits in the true pile.
nlohmann::json sensed_rating_json(const sensing::SensedRating& r);

}  // namespace pinch::cli
