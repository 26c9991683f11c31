// The depth camera's matrices, its presets, its checks and its JSON file.
#include "pinch/sensing/depth_camera.h"

#include <cmath>

#include "pinch/core/atomic_file.h"
#include "pinch/io/json_fields.h"

namespace pinch::sensing {

Eigen::Matrix4d DepthCamera::view() const {
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();  // optical frame (y down, z forward) to GL's eye frame
  flip(1, 1) = flip(2, 2) = -1.0;
  return flip * world_T_camera.inverse().matrix();
}

Eigen::Matrix4d DepthCamera::projection() const {
  // GL's window x of pixel u's centre is u + 0.5, and its window y counts from the bottom row
  const double n = near_mm, f = far_mm, w = width, h = height;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 * fx / w;
  p(0, 2) = 1 - 2 * (cx + 0.5) / w;
  p(1, 1) = 2 * fy / h;
  p(1, 2) = 2 * (cy + 0.5) / h - 1;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p;
}

Eigen::Vector3d DepthCamera::back_project(double u, double v, double z) const {
  return world_T_camera * Eigen::Vector3d((u - cx) / fx * z, (v - cy) / fy * z, z);
}

Eigen::Vector3d DepthCamera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = world_T_camera.inverse() * world;
  return {fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy, c.z()};
}

DepthCamera DepthCamera::second_viewpoint() const {
  DepthCamera s = *this;
  s.world_T_camera = world_T_camera * Eigen::Translation3d(baseline_mm, 0, 0);
  return s;
}

Eigen::Isometry3d overhead_pose(double height_mm) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // x along world x, y along world -y, looking down world -z
  T.translation() = Eigen::Vector3d(0, 0, height_mm);
  return T;
}

DepthCamera realsense_d435(double height_mm) {
  DepthCamera c;
  c.world_T_camera = overhead_pose(height_mm);
  return c;
}

DepthCamera phoxi_m(double height_mm) {
  DepthCamera c;
  c.model = "Photoneo PhoXi 3D Scanner M";
  c.width = 2064, c.height = 1544;
  c.fx = (c.width / 2.0) / std::tan(47.5 / 2 * M_PI / 180);
  c.fy = (c.height / 2.0) / std::tan(36.0 / 2 * M_PI / 180);
  c.cx = (c.width - 1) / 2.0, c.cy = (c.height - 1) / 2.0;
  c.near_mm = 458.0, c.far_mm = 1118.0;
  c.baseline_mm = 350.0;
  c.world_T_camera = overhead_pose(height_mm);
  return c;
}

void check_camera(const DepthCamera& c, const core::BinWalls& walls, const std::string& file) {
  auto fail = [&](const std::string& field, const std::string& why) { throw core::InputError(file, field, why); };
  if (c.width < 1 || c.height < 1 || c.width > kMaxImageSide || c.height > kMaxImageSide)
    fail("intrinsics.width", "image size outside [1, " + std::to_string(kMaxImageSide) + "] pixels");
  if (!(c.fx > 0) || !std::isfinite(c.fx)) fail("intrinsics.fx", "the focal length must be positive");
  if (!(c.fy > 0) || !std::isfinite(c.fy)) fail("intrinsics.fy", "the focal length must be positive");
  if (!(c.cx >= -0.5 && c.cx <= c.width - 0.5)) fail("intrinsics.cx", "the principal point must lie in the image");
  if (!(c.cy >= -0.5 && c.cy <= c.height - 0.5)) fail("intrinsics.cy", "the principal point must lie in the image");
  if (!(c.near_mm > 0)) fail("intrinsics.near_mm", "must be positive");
  if (!(c.near_mm < c.far_mm) || !std::isfinite(c.far_mm)) fail("intrinsics.far_mm", "near must be less than far");
  if (!(c.baseline_mm >= 0) || !std::isfinite(c.baseline_mm)) fail("intrinsics.baseline_mm", "must be 0 or more");
  const Eigen::Vector3d o = c.world_T_camera.translation();
  if (!o.allFinite()) fail("pose.position_mm", "NaN or infinite");
  if (o.z() <= 0) fail("pose.position_mm", "the camera is below the ground (z <= 0)");
  if (walls.present && std::abs(o.x()) < walls.half_width && std::abs(o.y()) < walls.half_width && o.z() < walls.height)
    fail("pose.position_mm", "the camera is inside the bin (below its rim, within its walls)");
}

namespace {

void read_intrinsics(io::JsonFields& f, DepthCamera& c) {
  c.model = f.string_or("model", c.model);
  c.width = static_cast<int>(f.has("width") ? f.integer("width", 1, kMaxImageSide) : c.width);
  c.height = static_cast<int>(f.has("height") ? f.integer("height", 1, kMaxImageSide) : c.height);
  for (auto [key, v] : {std::pair{"fx", &c.fx}, {"fy", &c.fy}, {"cx", &c.cx}, {"cy", &c.cy}, {"near_mm", &c.near_mm},
                        {"far_mm", &c.far_mm}, {"baseline_mm", &c.baseline_mm}})
    *v = f.number_or(key, *v, -kMaxRangeMm, kMaxRangeMm);
  f.finish();
}

Eigen::Isometry3d read_pose(io::JsonFields& f, const std::string& path) {
  if (f.string_or("frame", "world") != "world") f.fail("frame", "only \"world\" (the pile's frame) is supported");
  if (f.string_or("quaternion_order", "w x y z") != "w x y z") f.fail("quaternion_order", "only \"w x y z\" is supported");
  f.string_or("optical_frame", "");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = io::vec3(f.raw("position_mm"), path, f.name("position_mm"));
  T.linear() = io::quaternion_wxyz(f, "quaternion_wxyz");
  f.finish();
  return T;
}

}  // namespace

DepthCamera read_camera(const std::string& path) {
  const nlohmann::json j = io::parse_json(core::read_file(path), path);
  io::JsonFields f(j, path);
  f.expect_header("pinch-camera");
  if (f.string_or("units", "mm") != "mm") f.fail("units", "only \"mm\" is supported");
  const std::string preset = f.string_or("preset", "d435");
  DepthCamera c;
  if (preset == "d435") c = realsense_d435();
  else if (preset == "phoxi-m") c = phoxi_m();
  else f.fail("preset", "expected \"d435\" or \"phoxi-m\"");
  if (f.has("intrinsics")) {
    io::JsonFields in(f.raw("intrinsics"), path, "intrinsics");
    read_intrinsics(in, c);
  }
  if (f.has("pose")) {
    io::JsonFields p(f.raw("pose"), path, "pose");
    c.world_T_camera = read_pose(p, path);
  }
  f.finish();
  check_camera(c, {}, path);
  return c;
}

void write_camera(const std::string& path, const DepthCamera& c) {
  const Eigen::Quaterniond q(c.world_T_camera.linear());
  const Eigen::Vector3d t = c.world_T_camera.translation();
  nlohmann::json j{{"format", "pinch-camera"}, {"version", 1}, {"units", "mm"},
                   {"intrinsics", {{"model", c.model}, {"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy},
                                   {"cx", c.cx}, {"cy", c.cy}, {"near_mm", c.near_mm}, {"far_mm", c.far_mm},
                                   {"baseline_mm", c.baseline_mm}}},
                   {"pose", {{"frame", "world"}, {"optical_frame", "x right, y down, z along the view (OpenCV)"},
                             {"quaternion_order", "w x y z"}, {"position_mm", {t.x(), t.y(), t.z()}},
                             {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}}}};
  core::write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace pinch::sensing
