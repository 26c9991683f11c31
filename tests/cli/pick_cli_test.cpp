// pinch pick, clear and experiment --picks as a user runs them: the picks file with every physical parameter, the
// same bytes on a second run (which writes its frames) or on two threads, and bad values refused before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/clear.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/pile_file.h"
#include "pinch/render/image.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const std::string kSkeleton = test::source_path("assets/parts/conrod/skeleton.json");
// the CAD con-rod's top 10 % (or `top`; Δd 4 mm: under half the samples of Table I's 3 mm) in DIR/top.json and a pile of it
// in DIR/pile.json
void make_pile_and_set(const std::string& dir, const std::string& pile_args, const std::string& top = "10%") {
  const std::string pinch = test::pinch_binary(), part = test::source_path("assets/parts/conrod/conrod.stl");
  std::string out;
  ASSERT_EQ(test::run(pinch + " generate " + part + " --units mm -s " + kSkeleton + " -g " +
                          test::source_path("assets/grippers/parallel_jaw_50.json") + " --delta-d 4 -o " + dir + "/g.h5", &out), 0) << out;
  ASSERT_EQ(test::run(pinch + " select " + dir + "/g.h5 --top " + top + " -o " + dir + "/top.json", &out), 0) << out;
  ASSERT_EQ(test::run(pinch + " pile " + part + " --units mm -s " + kSkeleton + " " + pile_args + " -o " + dir + "/pile.json", &out), 0) << out;
}
}  // namespace

TEST(PickCli, PicksTheBestOptionAndRecordsThePhysicsThatMadeTheOutcome) {
  const std::string dir = test::temp_dir(), pinch = test::pinch_binary(), skel = kSkeleton;
  make_pile_and_set(dir, "--seed 1");
  std::string out;
  const std::string pick = pinch + " pick " + dir + "/pile.json --units mm -s " + skel + " --grasps " + dir + "/top.json --nominal " +
                           test::source_path("assets/parts/conrod/nominal.json");
  ASSERT_EQ(test::run(pick + " -o " + dir + "/picks.json", &out), 0) << out;
  const auto j = nlohmann::json::parse(core::read_file(dir + "/picks.json"));
  EXPECT_EQ(j["format"], "pinch-picks");
  EXPECT_EQ(j["physics"]["density_kg_m3"], 7850.0);
  EXPECT_EQ(j["physics"]["mu"], 0.5);
  EXPECT_EQ(j["physics"]["finger_force_N"], 40.0);
  ASSERT_GE(j["picks"].size(), 1u);
  EXPECT_EQ(j["picks"][0]["set"], "G");
  const std::string outcome = j["picks"][0]["outcome"];
  EXPECT_NE(std::find(bin_picking::kPickOutcomeNames.begin(), bin_picking::kPickOutcomeNames.end(), outcome),
            bin_picking::kPickOutcomeNames.end()) << outcome;
  EXPECT_NE(out.find("pick        G: part "), std::string::npos) << out;
  // deterministic, and the frames only watch: a short pick twice, once writing its frames, gives the same file
  const std::string short_pick = pinch + " pick " + dir + "/pile.json --units mm -s " + skel + " --grasps " + dir +
                                 "/top.json --lift-height 20 --hold-time 0.2";
  ASSERT_EQ(test::run(short_pick + " -o " + dir + "/a.json", &out), 0) << out;
  ASSERT_EQ(test::run(short_pick + " --frames " + dir + "/frames -o " + dir + "/b.json", &out), 0) << out;
  EXPECT_EQ(core::read_file(dir + "/a.json"), core::read_file(dir + "/b.json"));
  // planned for hold, each pick says its λ as the part lies and the limit that binds; the paper's plan does not
  ASSERT_EQ(test::run(short_pick + " --plan-for-hold -o " + dir + "/c.json", &out), 0) << out;
  const auto planned = nlohmann::json::parse(core::read_file(dir + "/c.json"))["picks"];
  ASSERT_GE(planned.size(), 1u);
  EXPECT_GT(planned[0]["lambda_pile"].get<double>(), 0.0);
  EXPECT_NE(std::find(grasp::kBindingLimitNames.begin(), grasp::kBindingLimitNames.end(), planned[0]["binding_limit"].get<std::string>()),
            grasp::kBindingLimitNames.end());
  EXPECT_NE(out.find(", lambda "), std::string::npos) << out;
  EXPECT_FALSE(nlohmann::json::parse(core::read_file(dir + "/a.json"))["picks"][0].contains("lambda_pile"));
  std::vector<std::string> pngs;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/frames")) pngs.push_back(e.path().filename().string());
  std::sort(pngs.begin(), pngs.end());
  ASSERT_GE(pngs.size(), 5u) << "0.1 s apart over closing, a 0.2 s lift and a 0.2 s hold";
  EXPECT_EQ(pngs.front(), "G_0_000.png");
  const render::Image first = render::read_png(dir + "/frames/" + pngs.front()), last = render::read_png(dir + "/frames/" + pngs.back());
  EXPECT_EQ(first.width, 960);
  EXPECT_EQ(first.height, 540);
  EXPECT_NE(first.rgba, last.rgba) << "the gripper and the part moved";
  // one part with one grasp, as asked, free or not (the approach is checked all the same)
  ASSERT_EQ(test::run(short_pick + " --part 0 --grasp 0 -o " + dir + "/one.json", &out), 0) << out;
  const auto one = nlohmann::json::parse(core::read_file(dir + "/one.json"));
  ASSERT_EQ(one["picks"].size(), 1u);
  EXPECT_EQ(one["picks"][0]["part"], 0);
  EXPECT_EQ(one["picks"][0]["grasp"], 0);
  EXPECT_NE(test::run(short_pick + " --grasp 0 -o " + dir + "/bad.json", &out), 0);
  EXPECT_NE(out.find("--grasp: needs --part"), std::string::npos) << out;
  EXPECT_NE(test::run(short_pick + " --part 999 -o " + dir + "/bad.json", &out), 0);
  EXPECT_NE(out.find("--part: the pile has"), std::string::npos) << out;
  // the same pick in MuJoCo: its own engine line in the physics, the same bytes twice
  ASSERT_EQ(test::run(short_pick + " --engine mujoco -o " + dir + "/m1.json", &out), 0) << out;
  ASSERT_EQ(test::run(short_pick + " --engine mujoco -o " + dir + "/m2.json", &out), 0) << out;
  EXPECT_EQ(core::read_file(dir + "/m1.json"), core::read_file(dir + "/m2.json"));
  const auto m = nlohmann::json::parse(core::read_file(dir + "/m1.json"));
  EXPECT_NE(m["physics"]["engine"].get<std::string>().find("MuJoCo"), std::string::npos);
  EXPECT_NE(test::run(short_pick + " --engine both -o " + dir + "/bad.json", &out), 0) << "both: the experiment's only";
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.json"));
  for (const std::string bad : {"--mu -1", "--finger-force 0", "--time-step nan"}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(test::run(pick + " " + bad + " -o " + dir + "/bad.json", &out), 0);
    EXPECT_NE(out.find(bad.substr(0, bad.find(' ')) + ": must be a number from"), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad.json"));
  }
}


TEST(PickCli, ClearsAPileAndRunsThePickExperimentWithTheSameBytesOnOneOrTwoThreads) {
  const std::string dir = test::temp_dir(), pinch = test::pinch_binary(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string nominal = test::source_path("assets/parts/conrod/nominal.json");
  make_pile_and_set(dir, "--seed 5 --count 8", "50%");
  std::string out;
  const std::string quick = " --lift-height 20 --hold-time 0.2";  // short picks: the whole clear and experiment run fast
  const std::string clear = pinch + " clear " + dir + "/pile.json --units mm -s " + kSkeleton + " --grasps " + dir + "/top.json --nominal " + nominal + quick;
  ASSERT_EQ(test::run(clear + " -o " + dir + "/clear.json --left " + dir + "/left.json", &out), 0) << out;
  const auto j = nlohmann::json::parse(core::read_file(dir + "/clear.json"));
  // the parts {G}'s clearing left are a pile again, in their order of addition
  if (j["sets"]["G"]["cleared"] != 8) {
    const core::Pile left = io::read_pile(dir + "/left.json");
    EXPECT_EQ(static_cast<int>(left.poses.size()), 8 - j["sets"]["G"]["cleared"].get<int>());
    EXPECT_EQ(left.spec.count, static_cast<int>(left.poses.size()));
  } else {
    EXPECT_FALSE(std::filesystem::exists(dir + "/left.json")) << "an emptied bin is no pile";
  }
  EXPECT_EQ(j["format"], "pinch-clear");
  EXPECT_EQ(j["physics"]["lift_height_mm"], 20.0);
  for (const char* set : {"G", "N"}) {
    SCOPED_TRACE(set);
    const auto& s = j["sets"][set];
    EXPECT_EQ(s["parts"], 8);
    int attempts = 0, successes = 0;
    for (const auto& a : s["attempts"]) attempts += 1, successes += a["outcome"] == "success";
    int by_outcome = 0;
    for (const auto& [name, count] : s["outcomes"].items()) by_outcome += count.get<int>();
    EXPECT_EQ(by_outcome, attempts);
    EXPECT_EQ(s["cleared"], successes);
    EXPECT_NEAR(s["cleared_share"].get<double>(), successes / 8.0, 1e-12);
    EXPECT_NE(std::find(bin_picking::kClearStopNames.begin(), bin_picking::kClearStopNames.end(), s["stop"].get<std::string>()),
              bin_picking::kClearStopNames.end());
  }
  EXPECT_NE(out.find("clear       G: "), std::string::npos) << out;
  EXPECT_NE(test::run(clear + " --max-failures 0 -o " + dir + "/bad.json", &out), 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.json"));

  const std::string experiment = pinch + " experiment " + part + " --units mm -s " + kSkeleton + " --grasps " + dir + "/top.json --nominal " +
                                 nominal + " --piles 2 --count 8 --seed 5 --picks --picks-per-pile 4 --clear-piles 1" + quick;
  ASSERT_EQ(test::run(experiment + " -j 1 --csv " + dir + "/a.csv --trials-csv " + dir + "/ta.csv --json", &out), 0) << out;
  const auto s = nlohmann::json::parse(out);
  EXPECT_EQ(s["piles"], 2);
  EXPECT_GE(s["prediction"]["trials"].get<int>(), 2);
  EXPECT_EQ(s["clearance"]["piles"], 1);
  for (const char* key : {"lift_check", "approach_path", "reach_cone", "closing_check"}) EXPECT_TRUE(s["checks"].contains(key)) << key;
  ASSERT_EQ(test::run(experiment + " -j 2 --csv " + dir + "/b.csv --trials-csv " + dir + "/tb.csv", &out), 0) << out;
  EXPECT_EQ(core::read_file(dir + "/a.csv"), core::read_file(dir + "/b.csv"));
  EXPECT_EQ(core::read_file(dir + "/ta.csv"), core::read_file(dir + "/tb.csv"));
  EXPECT_NE(out.find("ROC AUC"), std::string::npos) << out;
  // planned for hold: the same bytes on one or two threads, and the plan written into the file
  ASSERT_EQ(test::run(experiment + " --plan-for-hold -j 1 --csv " + dir + "/pa.csv", &out), 0) << out;
  ASSERT_EQ(test::run(experiment + " --plan-for-hold -j 2 --csv " + dir + "/pb.csv", &out), 0) << out;
  EXPECT_EQ(core::read_file(dir + "/pa.csv"), core::read_file(dir + "/pb.csv"));
  EXPECT_NE(core::read_file(dir + "/pa.csv").find("options by lambda as the part lies up to 3, then by free grasps"), std::string::npos);
  EXPECT_EQ(core::read_file(dir + "/a.csv").find("options by lambda as the part lies"), std::string::npos);
  ASSERT_EQ(test::run(clear + " --plan-for-hold -o " + dir + "/planned.json", &out), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(core::read_file(dir + "/planned.json"))["plan"].get<std::string>().rfind("for hold", 0), 0u);
  EXPECT_EQ(j["plan"], "the paper's");
}
