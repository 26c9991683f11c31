// Point-pair-feature voting (Drost et al. 2010), the classic for bin-picking: every pair of oriented model points
// hashed by (distance, three angles); scene pairs vote for a model point and a rotation about its normal; the votes'
// peaks, clustered, are the pose hypotheses.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pinch::sensing {

struct OrientedPoints {
  std::vector<Eigen::Vector3d> points, normals;  ///< unit normals
};

struct PoseHypothesis {
  Eigen::Isometry3d scene_T_model = Eigen::Isometry3d::Identity();
  double votes = 0.0;
};

class PointPairModel {
 public:
  /// `distance_step` (mm) and `angle_step` (rad) quantise the feature; pairs further apart than `max_distance` are
  /// left out (the part's diameter).
  PointPairModel(OrientedPoints model, double distance_step, double angle_step, double max_distance);
  /// Votes with every `ref_stride`-th of the `live` scene points as reference, paired with the live points within
  /// max_distance of it; the peaks clustered (poses within `cluster_mm` and two angle steps add up), most votes first.
  /// `threads` share the references (0: one per core); the result does not depend on how many.
  std::vector<PoseHypothesis> match(const OrientedPoints& scene, const std::vector<int>& live, int ref_stride,
                                    double cluster_mm, int threads = 0) const;
  int size() const { return static_cast<int>(model_.points.size()); }

 private:
  struct Entry {
    std::uint64_t key;
    int reference;
    float alpha;
  };
  /// reference r's strongest vote (votes 0: none); `votes` and `touched` are the caller's scratch, left cleared
  struct Grid;
  PoseHypothesis peak(const OrientedPoints& scene, const Grid& grid, int r, std::vector<int>& votes, std::vector<int>& touched) const;
  std::uint64_t key(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1, const Eigen::Vector3d& p2, const Eigen::Vector3d& n2) const;
  OrientedPoints model_;
  double distance_step_, angle_step_, max_distance_;
  int alpha_bins_;
  std::vector<Entry> table_;  ///< sorted by key
  /// pairs whose feature is shared by more model pairs than this (a flat face's: every pair in it looks alike)
  /// carry no pose and are not voted with
  std::size_t max_bucket_ = 0;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> buckets_;  ///< key: [first, last) in table_
};

}  // namespace pinch::sensing
