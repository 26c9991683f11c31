// The depth noise models: Dex-Net 2.0's gamma and interpolated Gaussian noise, Nguyen et al.'s axial and lateral
// noise, and missing pixels at grazing angles and in the second viewpoint's shadow.
#include "pinch/sensing/depth_noise.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace pinch::sensing {

std::string_view name(NoiseModel m) {
  switch (m) {
    case NoiseModel::kNone: return "none";
    case NoiseModel::kDexNet: return "dexnet";
    case NoiseModel::kNguyen: return "nguyen";
    case NoiseModel::kDropout: return "dropout";
  }
  return "none";
}

NoiseModel noise_model(const std::string& s) {
  for (NoiseModel m : {NoiseModel::kNone, NoiseModel::kDexNet, NoiseModel::kNguyen, NoiseModel::kDropout})
    if (name(m) == s) return m;
  throw std::invalid_argument("unknown noise model \"" + s + "\" (expected none, dexnet, nguyen or dropout)");
}

namespace {

void dexnet_noise(DepthFrame& f, std::mt19937_64& rng, const NoiseParams& p) {
  std::gamma_distribution<double> gamma(p.gamma_shape, 1.0 / p.gamma_shape);
  const double factor = gamma(rng);
  const int gw = std::max(1, f.width / p.gp_rescale), gh = std::max(1, f.height / p.gp_rescale);
  std::normal_distribution<double> gauss(0.0, p.gp_sigma_mm);
  std::vector<double> grid(static_cast<std::size_t>(gw) * gh);
  for (double& g : grid) g = gauss(rng);
  auto node = [&](int x, int y) { return grid[static_cast<std::size_t>(std::clamp(y, 0, gh - 1)) * gw + std::clamp(x, 0, gw - 1)]; };
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      float& z = f.at(u, v);
      if (z <= 0) continue;
      // the grid's node (i, j) sits at the centre of its block of rescale × rescale pixels
      const double gx = (u + 0.5) * gw / f.width - 0.5, gy = (v + 0.5) * gh / f.height - 0.5;
      const int x0 = int(std::floor(gx)), y0 = int(std::floor(gy));
      const double ax = gx - x0, ay = gy - y0;
      const double n = (1 - ay) * ((1 - ax) * node(x0, y0) + ax * node(x0 + 1, y0)) +
                       ay * ((1 - ax) * node(x0, y0 + 1) + ax * node(x0 + 1, y0 + 1));
      z = static_cast<float>(std::max(0.0, z * factor + n));
    }
}

// the angle between each pixel's surface normal and its ray, radians; negative where the normal is unknown
std::vector<double> incidence(const DepthFrame& f, const DepthCamera& c) {
  const std::vector<Eigen::Vector3f> normals = depth_normals(f, c);
  std::vector<double> theta(normals.size(), -1.0);
  const Eigen::Vector3d eye = c.world_T_camera.translation();
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      if (normals[i].isZero()) continue;
      const Eigen::Vector3d to_eye = (eye - c.back_project(u, v, f.at(u, v))).normalized();
      theta[i] = std::acos(std::clamp(normals[i].cast<double>().dot(to_eye), -1.0, 1.0));
    }
  return theta;
}

void nguyen_noise(DepthFrame& f, const DepthCamera& c, std::mt19937_64& rng) {
  const std::vector<double> theta = incidence(f, c);
  const DepthFrame ideal = f;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double kMaxTheta = M_PI / 2 - 1e-3;  // the model's terms grow without bound at a grazing ray
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      if (ideal.depth_mm[i] <= 0) continue;
      const double t = std::min(theta[i] < 0 ? 0.0 : theta[i], kMaxTheta), g = t / (M_PI / 2 - t);
      const double sigma_l = 0.8 + 0.035 * g;  // pixels
      const int su = std::clamp(u + int(std::lround(unit(rng) * sigma_l)), 0, f.width - 1);
      const int sv = std::clamp(v + int(std::lround(unit(rng) * sigma_l)), 0, f.height - 1);
      const double z = ideal.at(su, sv);
      if (z <= 0) {
        f.depth_mm[i] = 0;
        continue;
      }
      const double zm = z / 1000.0;
      const double sigma_z = 1.2 + 1.9 * (zm - 0.4) * (zm - 0.4) + 0.1 / std::sqrt(zm) * g * g;  // mm
      f.depth_mm[i] = static_cast<float>(std::max(0.0, z + unit(rng) * sigma_z));
    }
}

void dropout(DepthFrame& f, const DepthCamera& c, const DepthFrame& second, const NoiseParams& p) {
  const std::vector<double> theta = incidence(f, c);
  const DepthCamera s = c.second_viewpoint();
  const double grazing = p.grazing_deg * M_PI / 180;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      if (f.depth_mm[i] <= 0) continue;
      if (theta[i] > grazing) {
        f.depth_mm[i] = 0;
        continue;
      }
      const Eigen::Vector3d q = s.project(c.back_project(u, v, f.depth_mm[i]));
      const int su = int(std::lround(q.x())), sv = int(std::lround(q.y()));
      if (su < 0 || sv < 0 || su >= second.width || sv >= second.height) continue;  // outside its view: kept
      const float seen = second.at(su, sv);
      if (seen > 0 && seen < q.z() - p.shadow_tolerance_mm) f.depth_mm[i] = 0;
    }
}

}  // namespace

void add_noise(DepthFrame& frame, const DepthCamera& camera, NoiseModel model, unsigned seed, const DepthFrame* second,
               const NoiseParams& params) {
  std::mt19937_64 rng(seed);
  switch (model) {
    case NoiseModel::kNone: return;
    case NoiseModel::kDexNet: return dexnet_noise(frame, rng, params);
    case NoiseModel::kNguyen: return nguyen_noise(frame, camera, rng);
    case NoiseModel::kDropout:
      if (!second) throw std::logic_error("add_noise: the dropout model needs the second viewpoint's frame");
      return dropout(frame, camera, *second, params);
  }
}

}  // namespace pinch::sensing
