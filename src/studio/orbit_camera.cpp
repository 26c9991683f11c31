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

void OrbitCamera::fit_into(const std::vector<Eigen::Vector3d>& points, int w, int h, const Eigen::AlignedBox2d& free,
                           double margin) {
  if (points.empty() || w <= 0 || h <= 0 || free.isEmpty()) return;
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const Eigen::Vector3d c = box.center();
  // the view's axes (they do not depend on target or distance)
  target = c;
  distance = 1.0;
  const render::Camera cam = camera();
  const Eigen::Vector3d f = (cam.target - cam.eye).normalized(), s = f.cross(cam.up).normalized(), u = s.cross(f);
  const double t = std::tan(fov_deg * kDeg / 2), aspect = double(w) / h;
  // the free area in normalised device coordinates, shrunk by the margin
  const Eigen::Vector2d lo(2 * free.min().x() / w - 1, 1 - 2 * free.max().y() / h), hi(2 * free.max().x() / w - 1, 1 - 2 * free.min().y() / h);
  const Eigen::Vector2d mid = (lo + hi) / 2, half = (hi - lo) / 2 * (1 - margin);
  // the eye on the ray through the free area's centre; the smallest distance that shows every point inside it
  auto fits = [&](double D) {
    const Eigen::Vector3d eye = c - f * D - s * (mid.x() * t * aspect * D) - u * (mid.y() * t * D);
    for (const auto& p : points) {
      const Eigen::Vector3d d = p - eye;
      const double depth = f.dot(d);
      if (depth <= 1e-6) return false;
      const double x = s.dot(d) / (depth * t * aspect), y = u.dot(d) / (depth * t);
      if (std::abs(x - mid.x()) > half.x() || std::abs(y - mid.y()) > half.y()) return false;
    }
    return true;
  };
  double near = 1e-3, far = std::max(1.0, box.diagonal().norm()) * 1e3;
  if (!fits(far)) return;
  for (int k = 0; k < 60; ++k) {
    const double m = std::sqrt(near * far);
    (fits(m) ? far : near) = m;
  }
  distance = far;
  target = c - s * (mid.x() * t * aspect * far) - u * (mid.y() * t * far);
}

void OrbitCamera::standard(render::ViewDirection view) {
  using render::ViewDirection;
  if (view == ViewDirection::kTop) yaw = -90.0, pitch = 89.99;
  else if (view == ViewDirection::kFront) yaw = -90.0, pitch = 0.0;
  else if (view == ViewDirection::kIso) yaw = -45.0, pitch = 35.0;  // kCamera keeps the direction
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> OrbitCamera::ray(double px, double py, int w, int h) const {
  const render::Camera c = camera();
  const Eigen::Vector3d f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  const double t = std::tan(fov_deg * kDeg / 2), aspect = double(w) / std::max(1, h);
  const double x = (2.0 * px / w - 1.0) * t * aspect, y = (1.0 - 2.0 * py / h) * t;
  return {c.eye, (f + s * x + u * y).normalized()};
}

}  // namespace pinch::studio
