// Orbit, pan, zoom and picking rays of the studio camera.
#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pinch::studio {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

render::Camera OrbitCamera::camera() const {
  render::Camera c;
  const Eigen::Vector3d dir(std::cos(pitch * kDeg) * std::cos(yaw * kDeg), std::cos(pitch * kDeg) * std::sin(yaw * kDeg),
                            std::sin(pitch * kDeg));
  c.target = target;
  c.eye = target + dir * distance;
  // straight down, z cannot be up: use the yaw direction instead
  c.up = std::abs(pitch) > 89.0 ? Eigen::Vector3d(-std::cos(yaw * kDeg), -std::sin(yaw * kDeg), 0.0) : Eigen::Vector3d::UnitZ();
  c.fov_deg = fov_deg;
  return c;
}

void OrbitCamera::orbit(double dx, double dy) {
  yaw -= dx * 0.4;
  pitch = std::clamp(pitch + dy * 0.4, -89.9, 89.9);
}

void OrbitCamera::pan(double dx, double dy, int h) {
  const render::Camera c = camera();
  const Eigen::Vector3d f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  const double mm_per_pixel = 2.0 * distance * std::tan(fov_deg * kDeg / 2) / std::max(1, h);
  target += (-s * dx + u * dy) * mm_per_pixel;
}

void OrbitCamera::zoom(double steps) { distance = std::clamp(distance * std::pow(0.88, steps), 1.0, 1e6); }

void OrbitCamera::fit(const Eigen::AlignedBox3d& box, double aspect) {
  if (box.isEmpty()) return;
  target = box.center();
  const double radius = std::max(1.0, box.diagonal().norm() / 2);
  const double half = fov_deg * kDeg / 2;
  distance = radius / std::sin(std::min(half, std::atan(std::tan(half) * aspect))) * 0.8;
}

void OrbitCamera::standard(const char* view) {
  if (!std::strcmp(view, "top")) yaw = -90.0, pitch = 89.99;
  else if (!std::strcmp(view, "front")) yaw = -90.0, pitch = 0.0;
  else if (!std::strcmp(view, "iso")) yaw = -45.0, pitch = 35.0;  // anything else keeps the direction (fit only)
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> OrbitCamera::ray(double px, double py, int w, int h) const {
  const render::Camera c = camera();
  const Eigen::Vector3d f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  const double t = std::tan(fov_deg * kDeg / 2), aspect = double(w) / std::max(1, h);
  const double x = (2.0 * px / w - 1.0) * t * aspect, y = (1.0 - 2.0 * py / h) * t;
  return {c.eye, (f + s * x + u * y).normalized()};
}

}  // namespace pinch::studio
