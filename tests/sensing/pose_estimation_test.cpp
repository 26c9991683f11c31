// Pose estimation from the depth camera's cloud: a lone con-rod exactly, a pile's visible parts, symmetries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "pinch/bin_picking/pile.h"
#include "pinch/geom/conrod.h"
#include "pinch/sensing/depth_frame.h"
#include "pinch/sensing/pose_estimation.h"
#include "pinch/sensing/sensed_pile.h"

namespace pinch::sensing {
namespace {

const core::Mesh& conrod() {
  static const core::Mesh m = geom::make_conrod_mesh(geom::ConrodSpec{});
  return m;
}

Eigen::Vector3d centroid(const core::Mesh& m) {
  const core::Bounds b = core::bounds(m);
  return 0.5 * (b.min + b.max);
}

TEST(PoseEstimation, TheConrodsSymmetriesAreItsTwoFlips) {
  const auto group = part_symmetries(conrod(), 0.3);
  // mirror-symmetric about its mid-plane and about the plane through its long axis: together a half turn about the
  // long axis; a half turn about any other axis swaps the big and the small end
  EXPECT_EQ(group.size(), 2u);
}

TEST(PoseEstimation, ALoneConrodOnTheFloorIsFoundWithinHalfAMillimetreAndHalfADegree) {
  const core::Mesh& part = conrod();
  Eigen::Isometry3d truth = Eigen::Translation3d(12, -8, -core::bounds(part).min.z()) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  const DepthCamera cam = realsense_d435(700.0);
  DepthRenderer renderer(cam.width, cam.height);
  const DepthFrame f = renderer.render(cam, {&part, {truth}, {}});
  const Estimation e = estimate_poses(part, f, cam, {});
  ASSERT_GE(e.estimates.size(), 1u);
  int accepted = 0;
  for (const auto& est : e.estimates) accepted += est.accepted;
  EXPECT_EQ(accepted, 1);
  const PoseError err = pose_error(e.estimates[0].world_T_part, truth, part_symmetries(part, 0.3), centroid(part));
  EXPECT_LT(err.translation_mm, 0.5);
  EXPECT_LT(err.rotation_deg, 0.5);
  EXPECT_GT(e.estimates[0].fitness, 0.6);  // the bores' walls face the camera but are hidden behind their rims
  EXPECT_GT(e.estimates[0].consistency, 0.98);
}

TEST(PoseEstimation, AnEmptyBinGivesNoEstimateAndTheSameSeedTheSameEstimates) {
  const core::Mesh& part = conrod();
  const DepthCamera cam = realsense_d435(700.0);
  DepthRenderer renderer(cam.width, cam.height);
  const DepthFrame empty = renderer.render(cam, {&part, {}, {}});
  EXPECT_TRUE(estimate_poses(part, empty, cam, {}).estimates.empty());
  const core::Skeleton skeleton = geom::conrod_skeleton(geom::ConrodSpec{});
  const core::Pile pile = bin_picking::simulate_pile(part, skeleton, centroid(part), core::PileSpec{8, 3});
  const DepthFrame f = renderer.render(cam, {&part, pile.poses, {}});
  const Estimation a = estimate_poses(part, f, cam, {});
  EstimationParams one;
  one.threads = 1;
  const Estimation b = estimate_poses(part, f, cam, {}, one);
  ASSERT_EQ(a.estimates.size(), b.estimates.size());  // the same bytes on one thread and on every core
  for (std::size_t i = 0; i < a.estimates.size(); ++i)
    EXPECT_TRUE(a.estimates[i].world_T_part.matrix() == b.estimates[i].world_T_part.matrix());
  // over three piles of 8, the visible parts are found, partly hidden ones too, half of them within 1 mm and 1°
  // and nearly all within 2 mm and 2° (the goal's median)
  Sensor sensor(cam, part);
  int visible = 0, found = 0, named_none = 0;
  std::vector<double> translation, rotation;
  for (unsigned seed : {3u, 4u, 5u}) {
    const SensedPile s = sensor.sense(bin_picking::simulate_pile(part, skeleton, centroid(part), core::PileSpec{8, seed}), {});
    visible += s.visible();
    found += s.found();
    for (const auto& t : s.truth)
      if (t.estimate >= 0) translation.push_back(t.error.translation_mm), rotation.push_back(t.error.rotation_deg);
    for (int t : s.truth_of) named_none += t < 0;
  }
  std::printf("visible %d, found %d, estimates naming no part %d\n", visible, found, named_none);
  EXPECT_GE(visible, 18);
  EXPECT_GE(double(found) / visible, 0.8);
  EXPECT_LE(named_none, 1);
  std::sort(translation.begin(), translation.end());
  std::sort(rotation.begin(), rotation.end());
  EXPECT_LT(translation[translation.size() / 2], 1.0);
  EXPECT_LT(rotation[rotation.size() / 2], 1.0);
  EXPECT_LT(translation[translation.size() * 9 / 10], 2.0);
  EXPECT_LT(rotation[rotation.size() * 9 / 10], 2.0);
}

}  // namespace
}  // namespace pinch::sensing
