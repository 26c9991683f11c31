// The analytic parts the pick tests of both engines share: a box lying on the ground, gripped straight down.
#pragma once
#include <Eigen/Geometry>

#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"
#include "support/test_paths.h"

namespace pinch::test {

/// A box part in its own frame (centred at the origin) with a one-segment skeleton along x.
struct BoxPart {
  core::Mesh mesh;
  core::Skeleton skeleton;
  Eigen::Vector3d size;
  explicit BoxPart(const Eigen::Vector3d& s) : mesh(box_mesh(Eigen::Vector3d::Zero(), s)), size(s) {
    skeleton.nodes = {{-0.4 * s.x(), 0, 0}, {0.4 * s.x(), 0, 0}};
    skeleton.segments = {{0, 1}};
  }
};

/// The box lying on the ground at (x, y).
inline Eigen::Isometry3d on_ground(const BoxPart& b, double x = 0, double y = 0) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, b.size.z() / 2));
}

/// The gripper straight down onto the point, pinching along world y.
inline Eigen::Isometry3d top_down(const Eigen::Vector3d& at) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = at;
  return T;
}

}  // namespace pinch::test
