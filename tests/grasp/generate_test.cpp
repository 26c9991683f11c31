// End-to-end sampling: counts match the formula, results do not depend on threads, the con-rod looks like Table II.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>


#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/geom/conrod.h"
#include "pinch/grasp/diagnosis.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
geom::Part bundled_conrod() {
  return geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
}
core::Skeleton bundled_skeleton() { return io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")); }
core::GripperSpec bundled_gripper() { return describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")); }
}  // namespace

TEST(Generate, SameResultWithOneOrTwoThreads) {
  const geom::Part part = bundled_conrod();
  core::Params p;
  p.delta_d = 6.0;
  grasp::GenerateOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = grasp::generate_grasps(part, bundled_skeleton(), bundled_gripper(), p, one);
  const auto b = grasp::generate_grasps(part, bundled_skeleton(), bundled_gripper(), p, two);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].status, b.samples[i].status);
    ASSERT_EQ(a.samples[i].contact_begin, b.samples[i].contact_begin);
    ASSERT_TRUE(a.samples[i].pose.matrix() == b.samples[i].pose.matrix());
  }
  for (std::size_t i = 0; i < a.contacts.size(); ++i) ASSERT_TRUE(a.contacts[i].point == b.contacts[i].point);
}

TEST(Generate, ConrodWithTableIParameters) {
  const geom::Part part = bundled_conrod();
  const core::Skeleton skel = bundled_skeleton();
  const auto set = grasp::generate_grasps(part, skel, bundled_gripper(), core::Params{});
  // the paper's formula: Σ(⌊L_i/Δd⌋+1)·N_θ·N_φ
  std::size_t positions = 0;
  for (int i = 0; i < 5; ++i) positions += static_cast<std::size_t>(std::floor(skel.length(i) / 3.0 + 1e-9)) + 1;
  EXPECT_EQ(set.samples.size(), positions * set.grid.n_theta * set.grid.n_phi);
  EXPECT_NEAR(set.grid.average_radius, 9.4, 1.0);
  // a majority feasible (paper: 67.7%); bores and the eye walls make approaches from inside the eyes collide
  const double feasible = double(set.feasible()) / set.samples.size();
  EXPECT_GT(feasible, 0.5);
  EXPECT_LT(feasible, 0.8);
  // every feasible sample along a skeleton inside the part has something between its fingers
  EXPECT_EQ(set.count(core::GraspStatus::kEmpty), 0u);
  for (const auto& g : set.samples) {
    if (g.status != core::GraspStatus::kContacts) continue;
    int f1 = 0, f2 = 0;
    for (std::uint32_t k = 0; k < g.contact_count; ++k) {
      const auto& c = set.contacts[g.contact_begin + k];
      (c.finger == 1 ? f1 : f2)++;
      // each contact lies in the gripper's closing plane, inside Psi_g
      const Eigen::Vector3d local = g.pose.inverse() * c.point;
      ASSERT_NEAR(local.y(), 0.0, 1e-9);
      ASSERT_LE(std::abs(local.x()), 25.0 + 1e-9);
    }
    ASSERT_GT(f1, 0);
    ASSERT_GT(f2, 0);
  }
}

TEST(Generate, SkeletonChecksNameTheField) {
  const geom::Part part = bundled_conrod();
  core::Skeleton s = bundled_skeleton();
  s.nodes[2] = Eigen::Vector3d(0, 0, 0);  // in the big-end bore: inside the box, outside the solid
  try {
    grasp::check_skeleton(part, s, core::Params{}, "skel.json");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "skel.json: nodes[2]: outside the part's solid: nodes must lie inside the material");
  }
  s = bundled_skeleton();
  s.nodes[0] = Eigen::Vector3d(0, 500, 0);
  EXPECT_THROW(grasp::check_skeleton(part, s, core::Params{}, "skel.json"), core::InputError);
  s = bundled_skeleton();
  core::Params coarse;
  coarse.delta_d = 20.0;  // longer than the small-end crown
  const auto warnings = grasp::check_skeleton(part, s, coarse, "skel.json");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("segments[4]: shorter than delta_d"), std::string::npos);
}

// A flat sheet (no thickness) is wrapped, and a node in the wrap's margin is inside the solid: the bounding box it
// is checked against is the solid's, not the sheet's flat one
TEST(Generate, ANodeInAFlatSheetsWrapIsInsideItsBoundingBox) {
  core::Mesh sheet;
  sheet.vertices = {{0, 0, 0}, {60, 0, 0}, {60, 20, 0}, {0, 20, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const geom::Part part = geom::make_part(sheet, "sheet.stl");
  ASSERT_TRUE(part.repair.wrapped);
  ASSERT_EQ(part.report.bounds.size().z(), 0.0);
  core::Skeleton s;
  s.nodes = {{10, 10, 0.25 * part.repair.wrap_offset}, {50, 10, 0.25 * part.repair.wrap_offset}};
  s.segments = {{0, 1}};
  EXPECT_NO_THROW(grasp::check_skeleton(part, s, core::Params{}, "skel.json"));
  s.nodes[1].z() = 3 * part.repair.wrap_offset;  // beyond the wrap too
  EXPECT_THROW(grasp::check_skeleton(part, s, core::Params{}, "skel.json"), core::InputError);
}

TEST(Generate, CancelStopsEarly) {
  std::atomic<bool> cancel{true};
  grasp::GenerateOptions o;
  o.cancel = &cancel;
  EXPECT_THROW(grasp::generate_grasps(bundled_conrod(), bundled_skeleton(), bundled_gripper(), core::Params{}, o),
               grasp::Cancelled);
}

TEST(Generate, EverySampleIsReportedOnceAsItIsEvaluated) {
  const geom::Part part = bundled_conrod();
  core::Params p;
  p.delta_d = 8.0;
  std::mutex m;
  std::vector<int> seen_generate, seen_score;
  std::vector<double> q_seen;
  grasp::GenerateOptions o;
  auto set = [&] {
    core::GridShape grid = grasp::plan_grid(part, bundled_skeleton(), p);
    seen_generate.assign(grid.total, 0), seen_score.assign(grid.total, 0), q_seen.assign(grid.total, -1);
    o.on_evaluated = [&, grid](const core::GraspSample& g, double q) {
      std::lock_guard<std::mutex> lock(m);
      const std::size_t i = grid.flat(g.index);
      if (std::isnan(q)) ++seen_generate[i];
      else ++seen_score[i], q_seen[i] = q;
    };
    return grasp::generate_grasps(part, bundled_skeleton(), bundled_gripper(), p, o);
  }();
  grasp::score_grasps(set, p, o);
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const int expected = set.samples[i].status == core::GraspStatus::kContacts ? 1 : 0;
    ASSERT_EQ(seen_generate[i], expected) << i;
    ASSERT_EQ(seen_score[i], expected) << i;
    if (expected) ASSERT_EQ(q_seen[i], set.scores.q[i]) << i;
  }
}

// A part too big for the gripper: every pose of the 50 mm box gripper along a skeleton through a 120 mm cube puts
// a finger into it. The no-robust line says so and what to change; the con-rod's set has robust grasps and no line.
TEST(Generate, APartTooBigForTheGripperIsToldWhyNothingIsRobust) {
  const geom::Part cube = geom::make_part(test::box_mesh({0, 0, 0}, {120, 120, 120}), "cube.stl");
  core::Skeleton s;
  s.nodes = {{-30, 0, 0}, {30, 0, 0}};
  s.segments = {{0, 1}};
  core::Params p;
  p.delta_d = 6.0;
  const core::GraspSet set = grasp::generate_and_score(cube, s, bundled_gripper(), p);
  ASSERT_EQ(set.count(core::GraspStatus::kCollision), set.samples.size());
  const std::string why = grasp::explain_no_robust(set, p.rho);
  EXPECT_NE(why.find(std::to_string(set.samples.size()) + " of " + std::to_string(set.samples.size()) +
                     " poses put the open gripper into the part; a wider gripper"), std::string::npos) << why;
  EXPECT_EQ(grasp::explain_no_robust(grasp::generate_and_score(bundled_conrod(), bundled_skeleton(), bundled_gripper(), p), p.rho), "");
}

// the con-rod read in metres as if they were millimetres' thousands: the grid's limit is what it reaches first,
// and the refusal asks about the units; at its true size the same limit does not ask
TEST(Generate, APartAThousandTimesTooLargeIsAskedAboutItsUnits) {
  const geom::Part big = geom::make_part(test::box_mesh({0, 0, 0}, {60000, 170000, 22000}), "conrod_in_um.stl");
  core::Skeleton s;
  s.nodes = {{0, -60000, 0}, {0, 60000, 0}};
  s.segments = {{0, 1}};
  try {
    grasp::generate_grasps(big, s, bundled_gripper(), core::Params{});
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("conrod_in_um.stl: delta_d: the grid has ", 0), 0u) << what;  // the part's file and the field
    EXPECT_NE(what.find("more than the limit of"), std::string::npos) << what;
    EXPECT_NE(what.find("its thinnest extent 440 times the gripper's 50 mm opening: are its units right (--units)?"),
              std::string::npos) << what;
  }
  core::Params fine;
  fine.delta_d = 0.01;  // the limit reached on a part of the gripper's own size: no word about units
  try {
    grasp::generate_grasps(bundled_conrod(), bundled_skeleton(), bundled_gripper(), fine);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit of"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("units"), std::string::npos) << e.what();
  }
}
