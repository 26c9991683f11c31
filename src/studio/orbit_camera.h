// The studio viewport's camera: orbit about a target, pan, zoom, fit and the standard views (world z up, mm).
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pinch/render/draw_list.h"
#include "pinch/render/view_options.h"

namespace pinch::studio {

struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double yaw = -45.0, pitch = 35.0;  ///< degrees; yaw about world z from +x, pitch above the x-y plane
  double distance = 400.0;           ///< mm from the target
  double fov_deg = 30.0;

  render::Camera camera() const;
  void orbit(double dx_pixels, double dy_pixels);
  void pan(double dx_pixels, double dy_pixels, int viewport_height);
  void zoom(double wheel_steps);
  /// Frames the box; view "iso", "top" or "front" also sets the direction.
  void fit(const Eigen::AlignedBox3d& box, double aspect);
  /// Frames the points in the current direction so that every one shows inside `free` (pixels from the top left of
  /// a width x height viewport: the area the panels leave), centred there, with `margin` of it to spare.
  void fit_into(const std::vector<Eigen::Vector3d>& points, int width, int height, const Eigen::AlignedBox2d& free,
                double margin = 0.05);
  void standard(render::ViewDirection view);
  /// The world ray under a pixel (origin, unit direction).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> ray(double px, double py, int width, int height) const;
};

}  // namespace pinch::studio
