// Same inputs and seed, same bytes: databases, piles and experiment results with 1 or 2 threads and run again.
#include <gtest/gtest.h>

#include "pinch/io/sha256.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const std::string kConrod = test::source_path("assets/parts/conrod/conrod.stl");
const std::string kSkeleton = test::source_path("assets/parts/conrod/skeleton.json");
const std::string kGripper = test::source_path("assets/grippers/parallel_jaw_50.json");
std::string run_ok(const std::string& args) {
  std::string out;
  EXPECT_EQ(test::run(test::pinch_binary() + " " + args, &out), 0) << out;
  return out;
}
}  // namespace

TEST(Determinism, DatabasesAreByteIdenticalOnOneOrTwoThreadsAndAcrossRuns) {
  const std::string dir = test::temp_dir();
  const std::string base = "generate " + kConrod + " --units mm -s " + kSkeleton + " -g " + kGripper + " --delta-d 5 -o " + dir;
  run_ok(base + "/one.h5 -j 1");
  run_ok(base + "/two.h5 -j 2");
  run_ok(base + "/again.h5 -j 2");
  const std::string one = io::sha256_file(dir + "/one.h5");
  EXPECT_EQ(io::sha256_file(dir + "/two.h5"), one);
  EXPECT_EQ(io::sha256_file(dir + "/again.h5"), one);
}

TEST(Determinism, PilesAndExperimentsAreByteIdenticalOnOneOrTwoThreadsAndAcrossRuns) {
  const std::string dir = test::temp_dir();
  const std::string pile = "pile " + kConrod + " --units mm -s " + kSkeleton + " --count 8 --seed 4 -o " + dir;
  run_ok(pile + "/a.json");
  run_ok(pile + "/b.json");
  EXPECT_EQ(io::sha256_file(dir + "/a.json"), io::sha256_file(dir + "/b.json"));

  run_ok("generate " + kConrod + " --units mm -s " + kSkeleton + " -g " + kGripper + " --delta-d 5 -o " + dir + "/db.h5");
  run_ok("select " + dir + "/db.h5 --top 20% -o " + dir + "/set.json");
  const std::string experiment = "experiment " + kConrod + " --units mm -s " + kSkeleton + " --grasps " + dir +
                                 "/set.json --nominal " + test::source_path("assets/parts/conrod/nominal.json") +
                                 " --piles 4 --count 6 --candidates 4 --seed 7 --csv " + dir;
  run_ok(experiment + "/one.csv -j 1");
  run_ok(experiment + "/two.csv -j 2");
  run_ok(experiment + "/again.csv -j 2");
  const std::string one = io::sha256_file(dir + "/one.csv");
  EXPECT_EQ(io::sha256_file(dir + "/two.csv"), one);
  EXPECT_EQ(io::sha256_file(dir + "/again.csv"), one);
}

TEST(Determinism, SuggestionsDownTheFallbackChainAreByteIdenticalAcrossProcesses) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  GTEST_SKIP() << "bytes, not memory: the Release stage checks them";  // and the any-part loop runs these parts
#endif
  // MCF on the repaired mesh (the double-sided coupling), on an alpha wrap (the pinched con-rod, the inch hammer)
  // and the principal axis (the gear): two processes each, the same skeleton file
  const std::string dir = test::temp_dir();
  run_ok("make-test-parts -o " + dir);
  for (const char* part : {"coupling_double_sided.stl", "conrod_pinched_edge.stl", "hammer_inch.dae", "gear_many_teeth.stl"}) {
    SCOPED_TRACE(part);
    const std::string base = "suggest-skeleton " + dir + "/" + part + " -o " + dir + "/" + part;
    run_ok(base + ".a.json");
    run_ok(base + ".b.json");
    EXPECT_EQ(io::sha256_file(dir + "/" + part + ".a.json"), io::sha256_file(dir + "/" + part + ".b.json"));
  }
}
