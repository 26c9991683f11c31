// A pile as the cell sees it: the depth frame with noise, the pose estimates, and (for scoring only) how they
// compare with the true pile: which true parts are visible, which estimate names which part, and the pose errors.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "pinch/core/pile.h"
#include "pinch/sensing/depth_camera.h"
#include "pinch/sensing/depth_filter.h"
#include "pinch/sensing/depth_frame.h"
#include "pinch/sensing/depth_noise.h"
#include "pinch/sensing/pose_estimation.h"

namespace pinch::sensing {

struct SensingOptions {
  NoiseModel noise = NoiseModel::kNone;
  unsigned seed = 1;  ///< the noise's draws and the estimation's
  NoiseParams noise_params;
  /// the cell's conditioning of the noisy frame; default: conditioning_for(noise)
  std::optional<DepthConditioning> conditioning;
  EstimationParams estimation;
  /// a true part is visible when at least this share of the pixels it would cover alone are its own in the frame
  double min_visible_share = 0.25;
  /// an estimate names the nearest true part whose centroid lies within this share of the part's diagonal
  double match_share = 0.2;
};

/// How one true part fares (scoring only: the cell never knows it).
struct TruePartView {
  int alone_pixels = 0;  ///< pixels it covers with nothing else in the way
  int seen_pixels = 0;   ///< of those, the ones where it is the nearest surface in the pile
  bool visible = false;
  int estimate = -1;     ///< index into SensedPile::estimated's parts, -1 if none names it
  PoseError error;       ///< of that estimate, over the part's symmetries
};

struct SensedPile {
  DepthFrame frame;       ///< the frame with noise, as conditioned
  double floor_scale = 1.0;  ///< what the conditioning divided the depths by
  Estimation estimation;  ///< every estimate, accepted or not
  /// The accepted estimates as a pile, lowest centroid first (so the last ones are the top of the pile, as the
  /// last added are in a simulated pile); its spec and part are the true pile's.
  core::Pile estimated;
  std::vector<int> estimate_of;  ///< per estimated part: its index in estimation.estimates
  std::vector<int> truth_of;     ///< per estimated part: the true part it names, -1 for none (a false estimate)
  std::vector<TruePartView> truth;  ///< per true part
  double seconds_render = 0, seconds_estimate = 0;

  int visible() const;
  int found() const;  ///< visible true parts named by an estimate
  double recall() const { return visible() ? double(found()) / visible() : 0.0; }
};

/// A camera over piles of one part: its GL context, the part's symmetries and centroid, kept for many piles.
class Sensor {
 public:
  Sensor(const DepthCamera& camera, const core::Mesh& part);
  ~Sensor();
  /// Renders the pile, adds the noise, estimates the poses, and scores them against the pile.
  SensedPile sense(const core::Pile& pile, const SensingOptions& options);
  /// The ideal frame of the pile, without noise.
  DepthFrame ideal(const core::Pile& pile);
  const DepthCamera& camera() const { return camera_; }
  const core::Mesh& part() const { return part_; }
  const std::vector<Eigen::Isometry3d>& symmetries() const { return symmetries_; }
  const Eigen::Vector3d& centroid() const { return centroid_; }

 private:
  void score(const core::Pile& pile, const DepthFrame& ideal, const SensingOptions& options, SensedPile& out);
  DepthCamera camera_;
  const core::Mesh& part_;
  std::unique_ptr<DepthRenderer> renderer_;
  std::vector<Eigen::Isometry3d> symmetries_;
  Eigen::Vector3d centroid_;
};

}  // namespace pinch::sensing
