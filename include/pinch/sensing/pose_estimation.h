// Pose estimates of a pile's visible parts from its cloud: segmentation, then per segment a global registration of
// the part model (FPFH features, RANSAC) refined by ICP, through Open3D.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "pinch/core/mesh.h"
#include "pinch/core/pile.h"
#include "pinch/sensing/depth_frame.h"

namespace pinch::sensing {

struct EstimationParams {
  /// How pose hypotheses are found: point-pair-feature votes (Drost et al. 2010, the bin-picking classic), or
  /// FPFH feature correspondences with RANSAC (Rusu et al. 2009, Open3D's global registration). Both are refined by
  /// ICP and judged by the depth image.
  enum Method { kPointPairs, kFeatureRansac };
  Method method = kPointPairs;
  double voxel_mm = 0.0;          ///< cloud resolution; 0: the part's bounding-box diagonal / 50
  double floor_margin_mm = 3.0;   ///< points this close to the ground (or to a wall) are the bin's, not a part's
  int ransac_iterations = 20000;  ///< at most, per instance; fewer once 99.9 % confidence is reached
  int max_instances = 40;         ///< per segment: parts touching each other form one segment
  double min_fitness = 0.25;      ///< accepted when at least this share of the model's camera-facing points is seen
  double min_consistency = 0.9;   ///< and at most 10 % of those the image sees lie in front of what it sees there
  unsigned seed = 1;              ///< RANSAC's draws (our own generator: Open3D's is one per process)
  int threads = 0;                ///< over the segments; 0: one per core (the result does not depend on it)
};

/// One part found in the cloud, judged by the depth image: of the model points facing the camera at the estimate,
/// `fitness` is the share the image sees at their depth (within 1.5 voxels), `consistency` the share of those seen
/// at all that are not in front of what the image sees there (the image cannot see through a part).
/// inlier_rmse: the scene inliers' RMS distance to the model (mm).
struct PoseEstimate {
  Eigen::Isometry3d world_T_part = Eigen::Isometry3d::Identity();
  double fitness = 0.0, consistency = 0.0, inlier_rmse_mm = 0.0;
  int inliers = 0;       ///< scene points explained by this estimate
  bool accepted = false;  ///< fitness ≥ min_fitness
};

struct Estimation {
  std::vector<PoseEstimate> estimates;  ///< accepted or not, in the order found
  int cloud_points = 0, part_points = 0;  ///< the cloud, and what is left of it once the bin's points are removed
  int segments = 0;
  double voxel_mm = 0.0;
  /// The cloud's points once the bin's are removed (one per voxel), and the accepted estimate that explains each
  /// (index into estimates; -1: none, an unknown obstacle).
  std::vector<Eigen::Vector3d> points;
  std::vector<int> owner;
  int unexplained() const { return static_cast<int>(std::count(owner.begin(), owner.end(), -1)); }
};

/// Estimates the poses of the copies of `part` in the depth frame `camera` took. Deterministic for the same inputs
/// and seed, whatever the thread count (Open3D runs on one thread here).
Estimation estimate_poses(const core::Mesh& part, const DepthFrame& frame, const DepthCamera& camera,
                          const core::BinWalls& walls, const EstimationParams& params = {});

}  // namespace pinch::sensing

namespace pinch::sensing {

/// The rigid motions of the part frame that map the part onto itself within `tolerance_mm` (mean distance of its
/// surface samples): identity, and the turns by 180°, 120°, 90° and 60° about its principal axes through its centroid
/// that pass, closed under composition. A pose error is the smallest over them.
std::vector<Eigen::Isometry3d> part_symmetries(const core::Mesh& part, double tolerance_mm);
/// The part's symmetries at the tolerance the pose error and the closed grasp sets use: 0.2 % of its diagonal.
std::vector<Eigen::Isometry3d> part_symmetries(const core::Mesh& part);

struct PoseError {
  double translation_mm = 0.0, rotation_deg = 0.0;
  /// the part's symmetry S (part frame) the error was measured against: truth · S is the true pose the estimate
  /// found, the same surface as truth, with the part frame the estimate's grasps are placed in
  Eigen::Isometry3d symmetry = Eigen::Isometry3d::Identity();
};
/// The error of `estimate` against `truth` (both world_T_part), the smallest over the truth's symmetric poses
/// truth · S; the translation is that of the part's centroid `centroid` (part frame).
PoseError pose_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth,
                     const std::vector<Eigen::Isometry3d>& symmetries, const Eigen::Vector3d& centroid);

}  // namespace pinch::sensing
