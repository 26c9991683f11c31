// The offline sampler of Fig. 4 on all cores: poses, open-gripper collision, cross-sections and contacts.
#pragma once
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"

namespace pinch::grasp {

struct GenerateOptions {
  int threads = 0;  ///< 0: all hardware threads. Results do not depend on it.
  /// Called from worker threads with (positions done, positions in all); keep it cheap.
  std::function<void(std::size_t, std::size_t)> progress;
  const std::atomic<bool>* cancel = nullptr;  ///< set to stop early; generate_grasps then throws Cancelled
  /// Called from worker threads for each sample as it is evaluated, so a viewer can draw it at once: by
  /// generate_grasps for every sample that found contacts (q = NaN: not scored yet), by score_grasps for every
  /// scored sample with its q. The sample's contact_begin is not final during generate_grasps.
  std::function<void(const core::GraspSample&, double q)> on_evaluated;
};

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

/// Seconds spent in each phase, summed over threads (diagnostics only; never written to databases).
struct PhaseTimes {
  double collision = 0.0, slicing = 0.0, contacts = 0.0;  ///< generate_grasps
  double quality = 0.0;     ///< score_grasps: ε of every sample with contacts, summed over threads
  double robustness = 0.0;  ///< score_grasps: r, the robust rules and Q (one thread, wall)
  std::size_t epsilon_fallbacks = 0;  ///< ε sets the expanding polytope handed to qhull (degenerate steps)
};

/// Grids whose paper density (before the sample budget, sampling_grid.h) is larger than this are refused: a delta_d
/// that small asks for more than any budget should quietly thin out (each sample holds a pose: about 170 bytes).
constexpr std::size_t kMaxSamples = 10'000'000;

/// Resolves R (params.average_radius, or the mean surface-to-skeleton distance) and returns the grid.
core::GridShape plan_grid(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params);

/// Samples every (segment, d, θ, φ) of the grid and records status and contacts. The skeleton is used as given
/// (call check_skeleton first for user input). Throws InputError("", "delta_d", ...) for grids over kMaxSamples.
core::GraspSet generate_grasps(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                               const core::Params& params, const GenerateOptions& options = {},
                               PhaseTimes* times = nullptr);

/// Refuses skeletons that cannot be meant for this part: nodes outside the part's bounds, or (for a closed mesh)
/// outside the solid. Throws InputError(skeleton_file, "nodes[i]", why). Returns warnings (segments shorter than Δd).
std::vector<std::string> check_skeleton(const geom::Part& part, const core::Skeleton& skeleton, const core::Params& params,
                                        const std::string& skeleton_file);

}  // namespace pinch::grasp
