// The threaded paths, small enough to run under ThreadSanitizer: parallel generation and scoring (the pads' patches
// too), the studio's generation job (streamed preview, cancel, restart) and the parallel experiment. Results must
// not depend on the number of threads.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "generation_job.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/experiment.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/hold_probability.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
geom::Part conrod() { return geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre); }
core::Skeleton skeleton() { return io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")); }
core::GripperSpec gripper() { return describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")); }
}  // namespace

TEST(Threads, GenerateAndScoreGiveTheSameSetOnOneOrTwoThreads) {
  const geom::Part part = conrod();
  core::Params p;
  p.delta_d = 8.0;
  std::vector<core::GraspSet> sets;
  for (int threads : {1, 2}) {
    grasp::GenerateOptions o;
    o.threads = threads;
    core::GraspSet s = grasp::generate_grasps(part, skeleton(), gripper(), p, o);
    grasp::score_grasps(s, p, o);
    s.scores.columns.emplace_back("lambda_patch", grasp::lambda_patch(part, gripper(), p, s, threads));
    sets.push_back(std::move(s));
  }
  ASSERT_EQ(sets[0].samples.size(), sets[1].samples.size());
  EXPECT_EQ(sets[0].scores.q, sets[1].scores.q);
  EXPECT_EQ(sets[0].scores.Q, sets[1].scores.Q);
  EXPECT_EQ(sets[0].scores.flags, sets[1].scores.flags);
  EXPECT_EQ(sets[0].scores.columns, sets[1].scores.columns);  // the pads' patches, skeleton positions on threads
}

TEST(Threads, GenerationJobStreamsCancelsAndRestartsWhileTheUiReads) {
  const geom::Part part = conrod();
  core::Params p;
  p.delta_d = 8.0;
  studio::Job<core::GraspSet> job;
  auto stream = std::make_shared<studio::GenerationPreview>();
  io::GraspSelection preview;
  std::size_t version = 0;
  ASSERT_TRUE(job.start(studio::generation_work(part, skeleton(), gripper(), p, stream)));
  // the UI thread reads progress and previews while the job writes them, then cancels half-way
  for (int k = 0; k < 20 && !job.ready(); ++k) {
    stream->take(preview, version);
    (void)job.progress(), (void)job.rate(), (void)job.stage();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  job.cancel();
  job.wait();
  EXPECT_FALSE(job.take());  // a cancelled job's result is dropped, whether it finished or stopped
  EXPECT_FALSE(job.running());
  // a second run to the end: its result is the stable grasps the preview streamed
  ASSERT_TRUE(job.start(studio::generation_work(part, skeleton(), gripper(), p, stream)));
  while (!job.ready()) stream->take(preview, version);
  const auto set = job.take();
  ASSERT_TRUE(set);
  stream->take(preview, version);
  EXPECT_EQ(preview.grasps.size(), set->scores.count(core::GraspScores::kStable));
  EXPECT_GT(preview.grasps.size(), 0u);
}

TEST(Threads, ExperimentGivesTheSameResultsOnOneOrTwoThreads) {
  const geom::Part part = conrod();
  core::Params p;
  p.delta_d = 6.0;
  core::GraspSet s = grasp::generate_grasps(part, skeleton(), gripper(), p);
  grasp::score_grasps(s, p);
  std::vector<Eigen::Isometry3d> g, n;
  for (std::size_t i = 0; i < s.samples.size() && g.size() < 40; ++i)
    if (s.scores.flags[i] & core::GraspScores::kRobust) g.push_back(s.samples[i].pose);
  for (const auto& e : io::read_nominal_grasps(test::source_path("assets/parts/conrod/nominal.json"))) n.push_back(e.pose());
  std::vector<bin_picking::ExperimentResult> results;
  for (int threads : {1, 2}) {
    bin_picking::ExperimentSpec spec;
    spec.piles = 3;
    spec.pile.count = 6;
    spec.threads = threads;
    spec.measure_penetration = false;
    results.push_back(bin_picking::run_experiment(part, skeleton(), gripper(), g, n, spec));
  }
  ASSERT_EQ(results[0].piles.size(), results[1].piles.size());
  for (std::size_t k = 0; k < results[0].piles.size(); ++k) {
    EXPECT_EQ(results[0].piles[k].valid_generated, results[1].piles[k].valid_generated);
    EXPECT_EQ(results[0].piles[k].valid_nominal, results[1].piles[k].valid_nominal);
  }
}

TEST(Threads, HoldProbabilityGivesTheSameBytesOnOneOrTwoThreads) {
  const geom::Part part = conrod();
  core::Params p;
  p.delta_d = 6.0;
  p.draws = 4;
  core::GraspSet s = grasp::generate_grasps(part, skeleton(), gripper(), p);
  grasp::score_grasps(s, p);
  // the Monte Carlo draws only robust grasps: 30 samples with contacts stand in for them here
  for (std::size_t i = 0, k = 0; i < s.samples.size() && k < 30; ++i)
    if (s.samples[i].status == core::GraspStatus::kContacts) s.scores.flags[i] |= core::GraspScores::kRobust, ++k;
  grasp::GenerateOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = grasp::hold_probability(part, gripper(), p, s, one), b = grasp::hold_probability(part, gripper(), p, s, two);
  ASSERT_EQ(a.size(), s.samples.size());
  EXPECT_EQ(a, b);
}
