// The depth camera: depths of a known box, its cloud's plane, the noise models' statistics, bad camera files.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>

#include "pinch/core/error.h"
#include "pinch/sensing/depth_camera.h"
#include "pinch/sensing/depth_frame.h"
#include "pinch/sensing/depth_noise.h"
#include "support/test_paths.h"

namespace pinch::sensing {
namespace {

core::Mesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  core::Mesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back({(k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z()});
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.triangles.push_back({f[0], f[1], f[2]});
  return m;
}

DepthCamera small_camera(double height) {
  DepthCamera c = realsense_d435(height);
  c.width = 320, c.height = 180, c.fx = c.fy = 161.25, c.cx = 159.5, c.cy = 89.5;  // the D435's field at 1/4 size
  return c;
}

TEST(DepthCamera, AKnownBoxAtAKnownDistanceGivesItsDepthsAndItsTopFacesPlane) {
  const core::Mesh box = box_mesh({-40, -30, 0}, {40, 30, 50});
  const DepthCamera cam = small_camera(700.0);
  DepthRenderer renderer(cam.width, cam.height);
  const DepthFrame f = renderer.render(cam, {&box, {Eigen::Isometry3d::Identity()}, {}});
  // the optical axis meets the box's top at 650 mm and the ground at 700 mm; the depth buffer resolves far finer
  EXPECT_NEAR(f.at(160, 90), 650.0, 0.01);
  EXPECT_NEAR(f.at(5, 5), 700.0, 0.01);
  // the box's top seen from 650 mm spans 80 × 60 mm: 80 · 161.25 / 650 ≈ 19.8 px across
  int top = 0;
  for (int u = 0; u < f.width; ++u) top += std::abs(f.at(u, 90) - 650.0f) < 0.01f;
  EXPECT_NEAR(top, 80 * 161.25 / 650, 1.0);
  // the cloud's points above the ground fit the plane z = 50 with the normal +z
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : point_cloud(f, cam))
    if (p.z() > 25) pts.push_back(p);
  ASSERT_GT(pts.size(), 200u);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= pts.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
  const Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  EXPECT_NEAR(std::abs(n.z()), 1.0, 1e-6);
  EXPECT_NEAR(c.z(), 50.0, 0.01);
  for (const auto& p : pts) EXPECT_LE(std::abs(p.x()), 40.0 + 700.0 / 161.25);
}

TEST(DepthCamera, ProjectionAndBackProjectionAreInverse) {
  DepthCamera cam = realsense_d435(700.0);
  cam.world_T_camera = Eigen::Translation3d(30, -20, 650) * Eigen::AngleAxisd(M_PI * 0.9, Eigen::Vector3d(1, 0.2, 0).normalized());
  const Eigen::Vector3d p = cam.back_project(100.25, 600.5, 512.0), uvz = cam.project(p);
  EXPECT_NEAR(uvz.x(), 100.25, 1e-9);
  EXPECT_NEAR(uvz.y(), 600.5, 1e-9);
  EXPECT_NEAR(uvz.z(), 512.0, 1e-9);
  // the GL matrices put the same point at the same pixel (window coordinates: the pixel's centre is u + 0.5)
  const Eigen::Vector4d clip = cam.projection() * cam.view() * p.homogeneous();
  EXPECT_NEAR((clip.x() / clip.w() * 0.5 + 0.5) * cam.width - 0.5, 100.25, 1e-6);
  EXPECT_NEAR((0.5 - clip.y() / clip.w() * 0.5) * cam.height - 0.5, 600.5, 1e-6);
}

TEST(DepthNoise, DexNetsGammaAndGaussianNoiseHaveTheModelsMeanAndSpread) {
  const DepthCamera cam = small_camera(700.0);
  DepthFrame flat{cam.width, cam.height, std::vector<float>(cam.width * cam.height, 700.0f)};
  // the factor's spread over images: gamma(k = 1000, 1/k) has mean 1 and σ 1/√1000
  std::vector<double> means;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    DepthFrame f = flat;
    NoiseParams p;
    p.gp_sigma_mm = 0.0;
    add_noise(f, cam, NoiseModel::kDexNet, seed, nullptr, p);
    means.push_back(f.at(0, 0) / 700.0);
  }
  double m = 0, v = 0;
  for (double x : means) m += x;
  m /= means.size();
  for (double x : means) v += (x - m) * (x - m);
  v /= means.size() - 1;
  EXPECT_NEAR(m, 1.0, 4 * std::sqrt(1e-3 / 200));
  EXPECT_NEAR(std::sqrt(v), std::sqrt(1e-3), 0.25 * std::sqrt(1e-3));
  // the grid's nodes carry σ = 5 mm. Pixel (4i + 2, 4j + 2) lies 1/8 of a node past node (i, j) on each axis, so it
  // is 7/8 · n + 1/8 · n' per axis, with spread σ · (49/64 + 1/64) = σ · 0.78125
  DepthFrame f = flat;
  NoiseParams p;
  p.gamma_shape = 1e12;  // the factor at 1
  add_noise(f, cam, NoiseModel::kDexNet, 9, nullptr, p);
  double s = 0, s2 = 0;
  int n = 0;
  for (int v0 = 2; v0 + 4 < f.height; v0 += 4)
    for (int u0 = 2; u0 + 4 < f.width; u0 += 4) {
      const double d = f.at(u0, v0) - 700.0;
      s += d, s2 += d * d, ++n;
    }
  EXPECT_NEAR(s / n, 0.0, 4 * 5.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(s2 / n), 5.0 * 0.78125, 0.3);
}

TEST(DepthNoise, NguyensAxialSpreadFollowsTheRangeAndTheSameSeedGivesTheSameFrame) {
  const DepthCamera cam = small_camera(1000.0);
  const core::Mesh ground = box_mesh({-2000, -2000, -1}, {2000, 2000, 0});
  DepthRenderer renderer(cam.width, cam.height);
  const DepthFrame ideal = renderer.render(cam, {&ground, {Eigen::Isometry3d::Identity()}, {}});
  DepthFrame a = ideal, b = ideal;
  add_noise(a, cam, NoiseModel::kNguyen, 3);
  add_noise(b, cam, NoiseModel::kNguyen, 3);
  EXPECT_EQ(a.depth_mm, b.depth_mm);
  // a plane facing the camera (θ near 0 at the centre) at 1 m: σ_z = 1.2 + 1.9 · 0.36 = 1.884 mm
  double s2 = 0;
  int n = 0;
  for (int v = 60; v < 120; ++v)
    for (int u = 110; u < 210; ++u) {
      const double d = a.at(u, v) - ideal.at(u, v);
      s2 += d * d, ++n;
    }
  EXPECT_NEAR(std::sqrt(s2 / n), 1.884, 0.08);
}

TEST(DepthNoise, DropoutRemovesTheShadowBesideABoxAndGrazingFaces) {
  const core::Mesh box = box_mesh({-40, -30, 0}, {40, 30, 100});
  const DepthCamera cam = small_camera(700.0);
  DepthRenderer renderer(cam.width, cam.height);
  const SensedScene scene{&box, {Eigen::Isometry3d::Identity()}, {}};
  DepthFrame f = renderer.render(cam, scene);
  const DepthFrame second = renderer.render(cam.second_viewpoint(), scene);
  const int before = f.valid_pixels();
  add_noise(f, cam, NoiseModel::kDropout, 1, &second);
  // the second viewpoint sits 50 mm along +x: the ground just past the box's -x side is hidden from it. The shadow
  // is 50 · 100 / 600 ≈ 8.3 mm wide on the ground, ≈ 1.9 px at 700 mm in this quarter-size image
  const int lost = before - f.valid_pixels();
  EXPECT_GT(lost, 60 * 161.25 / 700 * 1.0);
  EXPECT_LT(lost, 60 * 161.25 / 700 * 4.0);
  EXPECT_GT(f.at(160, 90), 0.0f);  // the top stays
  EXPECT_THROW(add_noise(f, cam, NoiseModel::kDropout, 1, nullptr), std::logic_error);
  EXPECT_EQ(noise_model("dexnet"), NoiseModel::kDexNet);
  EXPECT_THROW(noise_model("kinect"), std::invalid_argument);
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string refusal(const std::string& text, const core::BinWalls& walls = {}) {
  const std::string path = testing::TempDir() + "/camera.json";
  write(path, text);
  try {
    check_camera(read_camera(path), walls, path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraFile, RefusesBadFocalLengthsRangesAndACameraInsideTheBinInOneLine) {
  const std::string head = R"({"format": "pinch-camera", "version": 1, )";
  EXPECT_NE(refusal(head + R"("intrinsics": {"fx": 0}})").find("intrinsics.fx"), std::string::npos);
  EXPECT_NE(refusal(head + R"("intrinsics": {"fy": -5}})").find("intrinsics.fy"), std::string::npos);
  EXPECT_NE(refusal(head + R"("intrinsics": {"near_mm": 900, "far_mm": 800}})").find("intrinsics.far_mm"), std::string::npos);
  EXPECT_NE(refusal(head + R"("intrinsics": {"width": 0}})").find("intrinsics.width"), std::string::npos);
  EXPECT_NE(refusal(head + R"("preset": "kinect"})").find("preset"), std::string::npos);
  EXPECT_NE(refusal(head + R"("lens": 3})").find("lens"), std::string::npos);
  const std::string inside = head + R"("pose": {"position_mm": [0, 0, 60], "quaternion_wxyz": [0, 1, 0, 0]}})";
  EXPECT_EQ(refusal(inside), "");  // no bin: above the ground is fine
  EXPECT_NE(refusal(inside, {true, 150.0, 100.0}).find("inside the bin"), std::string::npos);
  EXPECT_NE(refusal(head + R"("pose": {"position_mm": [0, 0, 60], "quaternion_wxyz": [1, 1, 0, 0]}})").find("quaternion"), std::string::npos);
  EXPECT_NE(refusal(R"({"format": "pinch-camera", "version": 1, "intrinsics": {"fx": )").find("camera.json"), std::string::npos);
  for (const auto& e : {refusal(head + R"("intrinsics": {"fx": 0}})")}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(CameraFile, WritesAndReadsBackEveryField) {
  DepthCamera c = phoxi_m(900.0);
  c.world_T_camera = Eigen::Translation3d(10, 20, 900) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const std::string path = testing::TempDir() + "/phoxi.json";
  write_camera(path, c);
  const DepthCamera r = read_camera(path);
  EXPECT_EQ(r.model, c.model);
  EXPECT_EQ(r.width, 2064);
  EXPECT_DOUBLE_EQ(r.fx, c.fx);
  EXPECT_DOUBLE_EQ(r.baseline_mm, 350.0);
  EXPECT_TRUE(r.world_T_camera.isApprox(c.world_T_camera, 1e-12));
}

}  // namespace
}  // namespace pinch::sensing
