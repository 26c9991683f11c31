// A depth camera over the bin: a real sensor's intrinsics and its pose in the pile's world frame, read from a file.
#pragma once
#include <Eigen/Geometry>
#include <string>

#include "pinch/core/pile.h"

namespace pinch::sensing {

/// Pinhole intrinsics in pixels (OpenCV's convention: u to the right, v down, pixel centres at integers), the
/// depth range in mm, and the optical frame's pose in the world frame (x right, y down, z along the view).
struct DepthCamera {
  std::string model = "Intel RealSense D435";
  int width = 1280, height = 720;
  double fx = 645.0, fy = 645.0, cx = 639.5, cy = 359.5;
  double near_mm = 280.0, far_mm = 3000.0;
  /// mm along the optical frame's +x to the second viewpoint (the projector or the other imager): a surface point
  /// it cannot see returns no depth (the shadow of the missing-pixel model).
  double baseline_mm = 50.0;
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();

  /// The view matrix of the optical frame (world to GL's eye frame: x right, y up, looking along -z).
  Eigen::Matrix4d view() const;
  /// GL's clip-space projection whose pixel (u, v) is the intrinsics' (u, v).
  Eigen::Matrix4d projection() const;
  /// The world point seen at pixel (u, v) at depth z (mm along the optical axis).
  Eigen::Vector3d back_project(double u, double v, double z_mm) const;
  /// Pixel (u, v) and depth (mm) of a world point; depth ≤ 0 behind the camera.
  Eigen::Vector3d project(const Eigen::Vector3d& world) const;
  /// The same camera moved along its own +x by the baseline: the second viewpoint.
  DepthCamera second_viewpoint() const;
};

/// Overhead at `height_mm` above the world origin, looking straight down, image x along world +x.
Eigen::Isometry3d overhead_pose(double height_mm);

/// Defaults with their sources (docs/sensing.md). D435 at 1280 × 720: f ≈ 645 px (Intel's D400 tuning guide),
/// min-Z 280 mm, stereo baseline 50 mm. PhoXi 3D Scanner M: 2064 × 1544, scanning range 458–1118 mm, its field of
/// view taken as the projector's 47.5° × 36.0° (Photoneo's wiki); its 350 mm baseline is our assumption.
DepthCamera realsense_d435(double height_mm = 700.0);
DepthCamera phoxi_m(double height_mm = 800.0);

/// Limits of a camera file's fields: one source for the reader and the checks.
inline constexpr int kMaxImageSide = 8192;
inline constexpr double kMaxRangeMm = 1e5;

/// Refuses a camera that cannot see the pile: non-positive focal lengths, near ≥ far, a centre outside the image,
/// or an optical centre inside the bin (below its rim within its walls, or below the ground). Throws
/// core::InputError(file, field, why).
void check_camera(const DepthCamera& camera, const core::BinWalls& walls, const std::string& file);

/// Strict reader and atomic writer of {"format": "pinch-camera", "version": 1, "preset"?, "intrinsics", "pose"}.
/// A "preset" ("d435" or "phoxi-m") fills every field; the file's own fields then override it. Throws
/// core::InputError(path, field, why).
DepthCamera read_camera(const std::string& path);
void write_camera(const std::string& path, const DepthCamera& camera);

}  // namespace pinch::sensing
