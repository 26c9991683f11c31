// The pads' contact patches: a face over the whole pad, a narrow bar, a cylinder's band, double-sided faces, a rigid
// motion, and λ of a bar held by torsion at its patch's torsional limit.
#include <gtest/gtest.h>

#include <cmath>

#include "pinch/geom/cross_section.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/contacts.h"
#include "pinch/grasp/load_resistance.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {

// The mean distance from the centre of a 2A × 2B rectangle, in closed form (polar integration over its quadrants).
double rectangle_mean_distance(double width, double height) {
  const double A = 0.5 * width, B = 0.5 * height, d = std::hypot(A, B);
  return (2.0 * A * B * d + A * A * A * std::log((d + B) / A) + B * B * B * std::log((d + A) / B)) / (6.0 * A * B);
}

std::array<core::PadPatch, 2> patches(const core::Mesh& mesh, const Eigen::Isometry3d& pose, double epsilon = 3.0) {
  const core::GripperSpec g;
  std::vector<int> all(mesh.triangles.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
  return grasp::pad_patches(mesh, all, pose, g, 30.0, epsilon);
}

core::Mesh flipped_copy_added(core::Mesh m) {
  const std::size_t n = m.triangles.size();
  for (std::size_t t = 0; t < n; ++t) m.triangles.push_back({m.triangles[t][0], m.triangles[t][2], m.triangles[t][1]});
  return m;
}

}  // namespace

TEST(ContactPatch, AFaceWiderThanThePadPressesAllOfIt) {
  const core::GripperSpec g;
  const auto p = patches(test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(30, 80, 120)), Eigen::Isometry3d::Identity());
  for (const auto& pad : p) {
    EXPECT_NEAR(pad.area, g.finger_width * g.pad_length, 1e-3);
    EXPECT_NEAR(pad.torsion_radius, rectangle_mean_distance(g.finger_width, g.pad_length), 0.01 * pad.torsion_radius);
    EXPECT_NEAR(pad.tilt_radius, 0.5 * std::min(g.finger_width, g.pad_length), 1e-4);
  }
  // the disc of the old model, for scale: a patch smaller than the pad turns more easily
  EXPECT_NEAR(grasp::disc_patch(5.0).torsion_radius, 10.0 / 3.0, 1e-6);
}

TEST(ContactPatch, ANarrowBarPressesOnlyItsOwnWidth) {
  const core::GripperSpec g;
  const double w = 4.0 * g.finger_width / grasp::kPatchCells;  // a whole number of the grid's cells
  const auto p = patches(test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(30, w, 120)), Eigen::Isometry3d::Identity());
  for (const auto& pad : p) {
    EXPECT_NEAR(pad.area, w * g.pad_length, 1e-3);
    EXPECT_NEAR(pad.torsion_radius, rectangle_mean_distance(w, g.pad_length), 0.01 * pad.torsion_radius);
    EXPECT_NEAR(pad.tilt_radius, 0.5 * w, 1e-4);
  }
}

TEST(ContactPatch, ACylinderAcrossThePadPressesTheBandWithinEpsilon) {
  // axis along z (the approach), radius 10: the surface lies within ε of the pad over |y| <= sqrt(2Rε - ε²)
  const core::GripperSpec g;
  const double R = 10.0, eps = 3.0, half = std::sqrt(2 * R * eps - eps * eps);
  const auto p = patches(test::cylinder_mesh(R, 200.0, 720), Eigen::Isometry3d::Identity(), eps);
  const double cell = g.finger_width / grasp::kPatchCells;
  for (const auto& pad : p) {
    EXPECT_NEAR(pad.area, 2 * half * g.pad_length, cell * g.pad_length);
    EXPECT_NEAR(pad.torsion_radius, rectangle_mean_distance(2 * half, g.pad_length), 0.03 * pad.torsion_radius);
    EXPECT_NEAR(pad.tilt_radius, half, cell);
  }
  // a tighter tolerance, a narrower band
  EXPECT_LT(patches(test::cylinder_mesh(R, 200.0, 720), Eigen::Isometry3d::Identity(), 0.5)[0].area, 0.5 * p[0].area);
}

TEST(ContactPatch, DoubleSidedFacesAndARigidMotionChangeNothing) {
  const core::Mesh bar = test::box_mesh(Eigen::Vector3d(0, 2.1, 0), Eigen::Vector3d(30, 6, 120));  // edges off the cell centres
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));  // tilted about y: the pads meet the bar's edges
  const auto ref = patches(bar, pose);
  const auto doubled = patches(flipped_copy_added(bar), pose);
  Eigen::Isometry3d T = Eigen::Translation3d(40, -7, 13) * Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized());
  core::Mesh moved = bar;
  for (auto& v : moved.vertices) v = T * v;
  const auto far = patches(moved, T * pose);
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(ref[j].area, 0.0f);
    EXPECT_EQ(doubled[j].area, ref[j].area);
    EXPECT_EQ(doubled[j].torsion_radius, ref[j].torsion_radius);
    EXPECT_NEAR(far[j].area, ref[j].area, 1e-3 * ref[j].area);
    EXPECT_NEAR(far[j].torsion_radius, ref[j].torsion_radius, 1e-3 * ref[j].torsion_radius);
    EXPECT_NEAR(far[j].tilt_radius, ref[j].tilt_radius, 1e-3 * ref[j].tilt_radius);
  }
}

TEST(ContactPatch, ABarHeldOffItsCentreOfMassTurnsAtItsOwnPatchesTorsionalLimit) {
  // a 6 mm bar between the pads, its centre of mass d across the gripper plane: torsion binds, at μF(b1 + b2)
  const core::GripperSpec g;
  const double w = 4.0 * g.finger_width / grasp::kPatchCells;
  const core::Mesh bar = test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(30, w, 120));
  std::vector<geom::SectionSegment> section;
  std::vector<core::Contact> contacts;
  std::array<core::PadPatch, 2> pads;
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  ASSERT_EQ(grasp::contacts_at(geom::TriangleIndex(bar), g, pose, 3.0, section, contacts), core::GraspStatus::kContacts);
  pads = patches(bar, pose);
  grasp::LoadModel m;
  m.grip_force = 40.0, m.mu = 0.5, m.mass = 0.8, m.gravity = 9.81;
  const double b = rectangle_mean_distance(w, g.pad_length);
  for (double d : {10.0, 40.0}) {
    m.centre_of_mass = Eigen::Vector3d(0, d, 0);
    const auto r = grasp::load_resistance(contacts.data(), contacts.size(), pose, pads, Eigen::Vector3d::UnitZ(), m);
    EXPECT_EQ(r.binding, grasp::BindingLimit::kTorsion) << d;
    EXPECT_NEAR(r.lambda, m.mu * m.grip_force * 2.0 * b / (m.mass * m.gravity * d), 0.01 * r.lambda) << d;
  }
}
