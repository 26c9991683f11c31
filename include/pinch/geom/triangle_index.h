// Clusters of nearby triangles with bounding spheres: ball and plane queries that skip most of a dense scan.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// A mesh's triangles in clusters of kClusterSize, split at the median of their centroids, each with a ball
/// that holds all its triangles. The queries answer exactly what a scan of every triangle would, in ascending
/// triangle order, so a section cut through them is the same, segment for segment.
class TriangleIndex {
 public:
  static constexpr int kClusterSize = 32;
  static constexpr int kGroupSize = 32;  ///< consecutive clusters (near each other: the split is recursive) a group


  explicit TriangleIndex(const core::Mesh& mesh);  ///< keeps a reference: the mesh must outlive the index
  const core::Mesh& mesh() const { return *mesh_; }

  /// The triangles of one ball query kept in their clusters, for many plane queries through the same region.
  struct Near {
    std::vector<int> triangles;            ///< ascending: triangles_near's answer
    std::vector<Eigen::Vector4d> balls;    ///< per kept cluster: centre (part frame, mm), radius
    std::vector<std::vector<int>> members; ///< per kept cluster: where its kept triangles are in `triangles`
  };
  Near near_clusters(const Eigen::Vector3d& centre, double radius) const;

  /// Of `near`, the triangles whose cluster the plane through `origin` with unit `normal` may cut, ascending: every
  /// triangle the plane cuts, and some it does not.
  static void crossing(const Near& near, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal, std::vector<int>& out);

  /// Positions in near.triangles of the triangles whose cluster's ball passes `keep`, ascending.
  static void select(const Near& near, const std::function<bool(const Eigen::Vector4d&)>& keep, std::vector<int>& positions);

  /// crossing(near_clusters(centre, radius), origin, normal) for a single plane, without the ball's full list.
  void near_crossing(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                     std::vector<int>& out) const;

  /// The slab lo <= axis . (x - origin) <= hi (unit axis, mm).
  struct Slab {
    Eigen::Vector3d origin, axis;
    double lo, hi;
  };
  /// near_crossing without the clusters that lie wholly outside `slab`: a section that is clipped to that band
  /// anyway (a grasp's Psi_g, a third of its ball) has the same segments inside it, in the same order.
  void near_crossing(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                     const Slab& slab, std::vector<int>& out) const;

 private:
  const core::Mesh* mesh_;
  std::vector<int> order_;                ///< triangles cluster by cluster; cluster c is order_[c*kClusterSize ...]
  std::vector<Eigen::Vector4d> balls_;    ///< per cluster: centre, radius (a little more than its farthest corner)
  std::vector<double> reach_;             ///< per cluster: the most |triangle centroid - centre| + triangle radius
  /// per group of kGroupSize clusters: a centre with the most |cluster centre - it| + the cluster's radius, and the
  /// same with its reach; a query skips a scan's thousands of clusters a group at a time
  std::vector<Eigen::Vector4d> group_balls_;
  std::vector<double> group_reach_;
  template <class Also, class Keep>  // keep(cluster, triangle) for each triangle in the ball whose cluster's ball passes also
  void visit(const Eigen::Vector3d& centre, double radius, Also&& also, Keep&& keep) const;
  template <class Also>  // the triangles of the ball whose cluster's ball passes also, ascending
  void kept_in_ball(const Eigen::Vector3d& centre, double radius, Also&& also, std::vector<int>& out) const;
  template <class Also, class Keep>
  void visit_cluster(std::size_t c, const Eigen::Vector3d& centre, double radius, int n, Also& also, Keep& keep) const;
};

}  // namespace pinch::geom
