// Every file of the committed bad-input corpus (tests/data/bad/, made by make_corpus.py) through the command that
// reads it: a non-zero exit, one line naming the file, no output left behind, and no hang or runaway memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "support/test_paths.h"

using namespace pinch;
namespace fs = std::filesystem;

namespace {
const std::string kConrod = test::source_path("assets/parts/conrod/conrod.stl");
const std::string kSkeleton = test::source_path("assets/parts/conrod/skeleton.json");
const std::string kGripper = test::source_path("assets/grippers/parallel_jaw_50.json");
const std::string kNominal = test::source_path("assets/parts/conrod/nominal.json");

// the command that reads a file of each kind; OUT is where it would write
std::string command_for(const std::string& kind, const std::string& file, const std::string& out, const std::string& fixtures) {
  const std::string g = " -g " + kGripper, s = " -s " + kSkeleton, db = fixtures + "/db.h5";
  if (kind == "mesh") return "info " + file;
  if (kind == "skeleton") return "generate " + kConrod + " --units mm -s " + file + g + " -o " + out;
  if (kind == "gripper") return "generate " + kConrod + " --units mm" + s + " -g " + file + " -o " + out;
  if (kind == "params") return "generate " + kConrod + " --units mm" + s + g + " -p " + file + " -o " + out;
  if (kind == "nominal")
    return "evaluate " + fixtures + "/pile.json --units mm --grasps " + fixtures + "/set.json --nominal " + file;
  if (kind == "scene") return "render " + file + " -o " + out;
  if (kind == "pile") return "evaluate " + file + " --units mm --grasps " + fixtures + "/set.json";
  if (kind == "grasp_set") return "evaluate " + fixtures + "/pile.json --units mm --grasps " + file;
  if (kind == "db") return "select " + file + " --top 10% -o " + out;
  if (kind == "description" || kind == "hand") return "describe-gripper " + file;
  if (kind == "batch") return "batch " + file + " -o " + out;
  if (kind == "camera") return "sense " + fixtures + "/pile.json --units mm --camera " + file + " -o " + out;
  return "";
}
}  // namespace

TEST(BadInput, EveryCorpusFileIsRefusedCleanly) {
  // fixtures the commands need besides the bad file: a small pile and grasp set of the con-rod
  const std::string base = test::temp_dir(), fixtures = base + "/fixtures";
  fs::create_directories(fixtures);
  std::string log;
  const std::string pinch = test::pinch_binary();
  ASSERT_EQ(test::run(pinch + " pile " + kConrod + " --units mm" + " -s " + kSkeleton + " --count 4 --seed 3 -o " + fixtures +
                      "/pile.json", &log), 0) << log;
  ASSERT_EQ(test::run(pinch + " generate " + kConrod + " --units mm -s " + kSkeleton + " -g " + kGripper + " --delta-d 4 -o " +
                      fixtures + "/db.h5", &log), 0) << log;
  ASSERT_EQ(test::run(pinch + " select " + fixtures + "/db.h5 --top 20% -o " + fixtures + "/set.json", &log), 0) << log;

  const fs::path corpus = test::source_path("tests/data/bad");
  std::map<std::string, int> tried;
  for (const auto& kind_dir : fs::directory_iterator(corpus)) {
    if (!kind_dir.is_directory()) continue;
    const std::string kind = kind_dir.path().filename();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kind_dir))
      if (e.is_regular_file()) files.push_back(e.path());  // hand/support/ holds what the bad hands point at
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      SCOPED_TRACE(file.string());
      const std::string out_dir = base + "/" + kind + "-" + file.stem().string();
      fs::create_directories(out_dir);
      const std::string out = out_dir + "/out" + (kind == "scene" ? ".png" : kind == "db" ? ".json" : ".h5");
      const std::string args = command_for(kind, file.string(), out, fixtures);
      ASSERT_FALSE(args.empty()) << "no command for corpus folder " << kind;
      // a hang or runaway allocation fails the test instead of the machine: 120 s and 4 GB of address space
      std::string output;
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
      const std::string limit = "";  // sanitizers reserve terabytes of address space for their shadow memory
#else
      const std::string limit = "ulimit -v 4000000; ";
#endif
      const int rc = test::run(limit + "timeout 120 " + pinch + " " + args, &output);
      EXPECT_NE(rc, 0) << output;
      EXPECT_NE(rc, 124) << "timed out";
      EXPECT_LT(rc, 128) << "killed by a signal: " << output;
      // one line, naming the file; warnings may come before it, so the last line is the error
      if (output.empty()) {
        ADD_FAILURE() << "no message";
        continue;
      }
      std::string last = output.substr(0, output.size() - 1);
      last = last.substr(last.find_last_of('\n') == std::string::npos ? 0 : last.find_last_of('\n') + 1);
      EXPECT_EQ(last.rfind("pinch: error: ", 0), 0u) << output;
      // a file that names a missing file: the error names the missing one
      const std::string named = file.stem().string().rfind("missing_", 0) == 0 ? "no such file" : file.filename().string();
      EXPECT_NE(last.find(named), std::string::npos) << "the error does not name the file: " << last;
      for (const auto& e : fs::directory_iterator(out_dir)) ADD_FAILURE() << "left behind: " << e.path();
      ++tried[kind];
    }
  }
  int total = 0;
  for (const auto& [kind, n] : tried) total += n, std::printf("bad %-8s %3d files refused\n", kind.c_str(), n);
  std::printf("bad inputs in all: %d\n", total);
  EXPECT_GE(total, 200);
  EXPECT_EQ(tried.size(), 13u);
}
