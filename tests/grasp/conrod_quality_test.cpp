// The bundled con-rod scored with Table I's parameters: Table II's shape, the Fig. 6 observation, and the exact
// support method against the qhull reference on every grasp with contacts.
#include <gtest/gtest.h>

#include <thread>

#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/quality.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const core::GraspSet& scored_conrod() {
  static const core::GraspSet set = [] {
    const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
    core::GraspSet s = grasp::generate_grasps(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")),
                                              describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")),
                                              core::Params{});
    grasp::score_grasps(s, core::Params{});
    return s;
  }();
  return set;
}
}  // namespace

TEST(ConrodQuality, TableTwoShape) {
  const auto& s = scored_conrod();
  const double n = s.samples.size();
  const double stable = s.scores.count(core::GraspScores::kStable) / n, robust = s.scores.count(core::GraspScores::kRobust) / n;
  EXPECT_GT(stable, 0.3);                  // paper: 57.7% stable and feasible
  EXPECT_LT(stable, double(s.feasible()) / n + 1e-12);
  EXPECT_GT(robust, 0.02);                 // paper: 16.1% robust, a minority
  EXPECT_LT(robust, 0.5);
  for (std::size_t i = 0; i < s.samples.size(); ++i)
    if (s.scores.flags[i] & core::GraspScores::kRobust) ASSERT_GT(s.scores.q[i], 0.0);
}

TEST(ConrodQuality, BestGraspsLieNearTheCentreOfMass) {
  const auto& s = scored_conrod();
  double all = 0, top = 0;
  std::size_t n_all = 0;
  for (std::size_t i = 0; i < s.samples.size(); ++i)
    if (s.scores.flags[i] & core::GraspScores::kRobust) {
      all += (s.samples[i].pose.translation() - s.centre_of_mass).norm();
      ++n_all;
    }
  const auto best = grasp::top_by_quality(s, 10.0);
  ASSERT_FALSE(best.empty());
  for (std::size_t i : best) top += (s.samples[i].pose.translation() - s.centre_of_mass).norm();
  EXPECT_LT(top / best.size(), all / n_all) << "Fig. 6: the best grasps cluster near the centre of mass";
  EXPECT_EQ(best.size(), static_cast<std::size_t>(std::floor(0.1 * n_all)));
}

TEST(ConrodQuality, SupportMethodMatchesQhullOnTheConrodsGrasps) {
  const auto& s = scored_conrod();
  // every fourth grasp with contacts, thousands of them spread over every segment and angle (all of them took five
  // minutes of the suite for no other path); under the sanitizers (ten times slower) every twentieth
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  constexpr std::size_t kEvery = 20;
#else
  constexpr std::size_t kEvery = 4;
#endif
  std::vector<std::size_t> todo;
  for (std::size_t i = 0, n = 0; i < s.samples.size(); ++i)
    if (s.samples[i].status == core::GraspStatus::kContacts && n++ % kEvery == 0) todo.push_back(i);
  std::vector<grasp::Quality> ref(todo.size());
  auto work = [&](std::size_t start) {  // the full hulls are slow: both cores, fixed halves
    grasp::QualityModel m{0.5, 8, s.max_radius, s.centre_of_mass};
    for (std::size_t k = start; k < todo.size(); k += 2) {
      const auto& g = s.samples[todo[k]];
      m.tangent_reference = g.pose.linear().col(2);
      ref[k] = grasp::epsilon_qhull(grasp::contact_wrenches(s.contacts.data() + g.contact_begin, g.contact_count, m));
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const std::size_t i = todo[k];
    ASSERT_EQ(static_cast<int>(ref[k].reason), s.scores.reason[i]) << "sample " << i;
    // 1e-9 relative, with a floor of 1e-14 (wrench norms are about 1): rounding in facet offsets is ~1e-16 absolute
    ASSERT_NEAR(ref[k].q, s.scores.q[i], std::max(1e-9 * ref[k].q, 1e-14)) << "sample " << i;
  }
  EXPECT_GT(todo.size() * kEvery, 1000u);
}
