// The pinch program as a user runs it: reports, databases, exports, errors and interruptions.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <fstream>

#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const std::string kConrod = test::source_path("assets/parts/conrod/conrod.stl");
const std::string kSkeleton = test::source_path("assets/parts/conrod/skeleton.json");
const std::string kGripper = test::source_path("assets/grippers/parallel_jaw_50.json");
std::string cmd(const std::string& args) { return test::pinch_binary() + " " + args; }
}  // namespace

TEST(Cli, InfoJson) {
  std::string out;
  ASSERT_EQ(test::run(cmd("info --units mm --json " + kConrod), &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(j["units"], "mm");
  EXPECT_GT(j["volume_mm3"].get<double>(), 40000.0);
}

TEST(Cli, GenerateThenExport) {
  const std::string dir = test::temp_dir();
  std::string out;
  ASSERT_EQ(test::run(cmd("generate " + kConrod + " -s " + kSkeleton + " -g " + kGripper + " --units mm --delta-d 4 -o " +
                            dir + "/db.h5 --json"), &out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  const std::size_t n = j["samples"];
  EXPECT_EQ(n, j["positions"].get<std::size_t>() * j["n_theta"].get<std::size_t>() * j["n_phi"].get<std::size_t>());
  EXPECT_EQ(io::read_grasp_db(dir + "/db.h5").samples.size(), n);
  ASSERT_EQ(test::run(cmd("export " + dir + "/db.h5 -f json -o " + dir + "/db.json"), &out), 0) << out;
  const auto e = nlohmann::json::parse(core::read_file(dir + "/db.json"));
  EXPECT_EQ(e["grasps"].size(), n);
  EXPECT_EQ(e["grasps"][0]["quaternion_wxyz"].size(), 4u);
  EXPECT_TRUE(e["grasps"][0].contains("Q"));
  ASSERT_EQ(test::run(cmd("select " + dir + "/db.h5 --top 10% -o " + dir + "/set.json --json"), &out), 0) << out;
  const auto sel = nlohmann::json::parse(out);
  EXPECT_EQ(sel["selected"].get<std::size_t>(), std::max<std::size_t>(1, sel["robust"].get<std::size_t>() / 10));
  EXPECT_EQ(sel["robust"].get<std::size_t>(), j["robust"].get<std::size_t>());
  const auto set = io::read_grasp_selection(dir + "/set.json");
  ASSERT_EQ(set.grasps.size(), sel["selected"].get<std::size_t>());
  for (std::size_t k = 1; k < set.grasps.size(); ++k) EXPECT_GE(set.grasps[k - 1].Q, set.grasps[k].Q) << "best first";
  for (const auto& g : set.grasps) {
    EXPECT_GT(g.Q, 0.0);
    EXPECT_LE(g.Q, 1.0);  // q̂ and r̂ peak at different grasps, so the best Q is usually below 1
  }
  EXPECT_NE(test::run(cmd("select " + dir + "/db.h5 --top 0% -o " + dir + "/x.json"), &out), 0);
  EXPECT_NE(out.find("--top"), std::string::npos);
  ASSERT_EQ(test::run(cmd("export " + dir + "/db.h5 -f csv -o " + dir + "/db.csv"), &out), 0) << out;
  std::ifstream csv(dir + "/db.csv");
  std::size_t lines = 0;
  for (std::string l; std::getline(csv, l);) lines += !l.empty() && l[0] != '#';
  EXPECT_EQ(lines, n + 1);  // header + one row per sample
}

TEST(Cli, BadInputGivesOneLineNamingTheFileAndNonZeroExit) {
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/bad.json") << R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,0,0]],"segments":[[0,1]]})";
  std::ofstream(dir + "/garbage.stl") << "this is not a mesh";
  std::ofstream(dir + "/tiny.json") << R"({"format":"pinch-gripper","version":1,"max_opening":2,"finger_length":100,
    "finger_width":16,"finger_thickness":8,"pad_length":20,"insertion_depth":10,"palm_width":90,"palm_depth":40,"palm_height":30})";
  struct Case { std::string args, must_name; };
  const std::vector<Case> cases = {
      {"generate " + kConrod + " -s " + dir + "/bad.json -g " + kGripper + " -o " + dir + "/o.h5", "bad.json: segments[0]"},
      {"info " + dir + "/garbage.stl", "garbage.stl"},
      {"info " + dir + "/missing.stl", "missing.stl: no such file"},
      {"generate " + kConrod + " -s " + kSkeleton + " -g " + dir + "/tiny.json -o " + dir + "/o.h5 --units mm", "tiny.json: max_opening"},
      {"generate " + kConrod + " -s " + kSkeleton + " -g " + kGripper + " -o " + dir + "/o.h5 --delta-d nan", "--delta-d"},
      {"export " + dir + "/garbage.stl -o " + dir + "/x.json", "garbage.stl: not a pinch grasp database"},
      {"generate " + kConrod + " -s " + kSkeleton + " -g " + kGripper + " -o " + dir + "/o.h5 --units mm --delta-d 0.01", "conrod.stl: delta_d: the grid has"},
      {"render --part " + kConrod + " --units mm --filter sparkly -o " + dir + "/o.png", "--filter: expected all, feasible"},
      {"render --part " + kConrod + " --units mm --colour-by quality -o " + dir + "/o.png", "--colour-by: expected a measure: q, r, Q, lambda, p_hold"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    std::string out;
    EXPECT_NE(test::run(cmd(c.args), &out), 0);
    EXPECT_NE(out.find(c.must_name), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.h5")) << "no output from a failed run";
  EXPECT_FALSE(std::filesystem::exists(dir + "/o.png"));
}

TEST(Cli, InterruptedGenerateLeavesThePreviousDatabase) {
  const std::string dir = test::temp_dir();
  const std::string db = dir + "/db.h5";
  std::string out;
  const std::string base = cmd("generate " + test::source_path("assets/parts/conrod/conrod_scan.stl") + " -s " + kSkeleton +
                                 " -g " + kGripper + " --units mm -o " + db);
  ASSERT_EQ(test::run(base + " --delta-d 9", &out), 0) << out;
  const std::string before = core::read_file(db);
  // a dense run, interrupted a moment in: the old file must survive, with no temporary left beside it
  const int rc = test::run("timeout --preserve-status -s INT 1 " + base + " --delta-d 0.05 --delta-theta 0.3 --delta-phi 0.3", &out);
  EXPECT_EQ(rc, 130) << out;
  EXPECT_EQ(core::read_file(db), before);
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "db.h5");
}

TEST(Cli, PileEvaluateExperiment) {
  const std::string dir = test::temp_dir();
  std::string out;
  ASSERT_EQ(test::run(cmd("pile " + kConrod + " --units mm -s " + kSkeleton + " --count 6 --seed 2 -o " + dir + "/pile.json --json"),
                      &out), 0) << out;
  const auto p = nlohmann::json::parse(out);
  EXPECT_EQ(p["parts"], 6);
  // the nominal file doubles as a small grasp set here: evaluate needs a selection, so make one from a database
  ASSERT_EQ(test::run(cmd("generate " + kConrod + " -s " + kSkeleton + " -g " + kGripper + " --units mm --delta-d 4 -o " + dir +
                          "/db.h5 --json"), &out), 0) << out;
  ASSERT_EQ(test::run(cmd("select " + dir + "/db.h5 --top 20% -o " + dir + "/set.json"), &out), 0) << out;
  const std::string nominal = test::source_path("assets/parts/conrod/nominal.json");
  ASSERT_EQ(test::run(cmd("evaluate " + dir + "/pile.json --units mm --grasps " + dir + "/set.json --nominal " + nominal +
                          " --candidates 4 --json"), &out), 0) << out;
  const auto e = nlohmann::json::parse(out);
  EXPECT_LE(e["generated"]["valid_options"].get<int>(), 4);
  EXPECT_EQ(e["generated"]["ranking"].size(), e["generated"]["valid_options"].get<std::size_t>());
  ASSERT_EQ(test::run(cmd("experiment " + kConrod + " --units mm -s " + kSkeleton + " --grasps " + dir + "/set.json --nominal " +
                          nominal + " --piles 2 --count 5 --candidates 3 --no-penetration --csv " + dir + "/exp.csv --json"),
                      &out), 0) << out;
  const auto x = nlohmann::json::parse(out);
  EXPECT_EQ(x["piles"], 2);
  EXPECT_EQ(x["nominal"]["q"].size(), 6u) << "{N} is scored by the same quality code";
  EXPECT_TRUE(std::filesystem::exists(dir + "/exp.csv"));
  // a damaged pile file is refused with its field named
  std::ofstream(dir + "/bad.json") << R"({"format":"pinch-pile","version":1,"part":{"file":"x"},"seed":1,"count":2,"parts":[]})";
  EXPECT_NE(test::run(cmd("evaluate " + dir + "/bad.json --grasps " + dir + "/set.json"), &out), 0);
  EXPECT_NE(out.find("bad.json: parts: expected one entry per part"), std::string::npos) << out;
}
