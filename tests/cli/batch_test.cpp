// pinch batch: the same shard and summary bytes on 1, 2 and 4 MPI ranks as in a plain run; a second run skips
// every job by its checksums; a damaged shard is made again; a bad job is its record's error, not the batch's end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pinch/core/atomic_file.h"
#include "support/test_paths.h"

using namespace pinch;
namespace fs = std::filesystem;

namespace {
std::string manifest_in(const std::string& dir) {
  const std::string m = dir + "/manifest.json";
  std::ofstream(m) << R"({"format": "pinch-batch", "version": 1,
  "defaults": {"units": "mm", "gripper": ")" << test::source_path("assets/grippers/parallel_jaw_50.json")
                   << R"(", "params": {"delta_d": 4.0}, "piles": 2, "count": 10, "picks": true},
  "jobs": [
    {"name": "conrod", "part": ")" << test::source_path("assets/parts/conrod/conrod.stl") << R"(", "skeleton": ")"
                   << test::source_path("assets/parts/conrod/skeleton.json") << R"("},
    {"name": "conrod_suggested", "part": ")" << test::source_path("assets/parts/conrod/conrod.stl") << R"("},
    {"name": "scan", "part": ")" << test::source_path("assets/parts/conrod/conrod_scan.stl") << R"(", "skeleton": ")"
                   << test::source_path("assets/parts/conrod/skeleton.json") << R"(", "seed": 5},
    {"name": "not_a_mesh", "part": ")" << m << R"("}
  ]})";
  return m;
}

std::string mpirun(int ranks) {
  // CI runs as root, which OpenMPI refuses unless told
  return "mpirun -np " + std::to_string(ranks) + " --oversubscribe" + (geteuid() == 0 ? " --allow-run-as-root " : " ");
}
}  // namespace

TEST(Batch, RanksShareTheJobsAndGiveThePlainRunsBytesAndAResumeSkipsWhatIsDone) {
  const std::string dir = test::temp_dir(), manifest = manifest_in(dir), pinch = test::pinch_binary();
  std::string log;
  ASSERT_EQ(test::run(pinch + " batch " + manifest + " -o " + dir + "/plain -j 1", &log), 2) << log;
  EXPECT_NE(log.find("1 job(s) failed"), std::string::npos) << log;
  const std::string summary = core::read_file(dir + "/plain/summary.csv");
  EXPECT_NE(summary.find("\nconrod,"), std::string::npos);
  EXPECT_NE(summary.find("not_a_mesh"), std::string::npos);
  EXPECT_NE(summary.find("manifest.json: mesh: "), std::string::npos) << "the bad job's error is in the summary:\n" << summary;
  for (int ranks : {2, 4}) {
    const std::string out = dir + "/ranks" + std::to_string(ranks);
    ASSERT_NE(test::run(mpirun(ranks) + pinch + " batch " + manifest + " -o " + out + " -j 1", &log), 0) << log;
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir + "/plain")) {
      SCOPED_TRACE(e.path().string());
      EXPECT_EQ(core::read_file(e.path().string()), core::read_file(out + "/" + e.path().filename().string()));
      ++files;
    }
    EXPECT_EQ(files, 1 + 3 * 2 + 1) << "summary, three shards with their records, the bad job's record";
  }
  // again: every job that was done is skipped, verified by its checksums; the failed one is tried again
  ASSERT_EQ(test::run(pinch + " batch " + manifest + " -o " + dir + "/plain -j 1", &log), 2) << log;
  EXPECT_EQ(log.find("samples"), std::string::npos) << log;
  EXPECT_NE(log.find("not_a_mesh: failed"), std::string::npos) << log;
  // a damaged shard is made again, to the same bytes
  const std::string shard = dir + "/plain/scan.h5", good = core::read_file(shard);
  std::ofstream(shard, std::ios::app) << "damage";
  ASSERT_EQ(test::run(pinch + " batch " + manifest + " -o " + dir + "/plain -j 1", &log), 2) << log;
  EXPECT_NE(log.find("job         scan ("), std::string::npos) << log;
  EXPECT_EQ(core::read_file(shard), good);
}

TEST(Batch, SlurmArrayTasksShareTheJobsAndTheMergeGivesThePlainRunsBytes) {
  const std::string dir = test::temp_dir(), manifest = manifest_in(dir), pinch = test::pinch_binary();
  std::string log;
  ASSERT_EQ(test::run(pinch + " batch " + manifest + " -o " + dir + "/plain -j 1", &log), 2) << log;
  for (int task = 0; task < 3; ++task) {  // three tasks for four jobs: task 0 takes jobs 0 and 3
    const std::string env = "SLURM_ARRAY_TASK_ID=" + std::to_string(10 + task) + " SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_COUNT=3 ";
    EXPECT_EQ(test::run(env + pinch + " batch " + manifest + " -o " + dir + "/array -j 1", &log), 0) << log;
    EXPECT_NE(log.find(task == 0 ? "job         conrod (worker 0 of 3)" : task == 1 ? "job         conrod_suggested (worker 1 of 3)"
                                                                           : "job         scan (worker 2 of 3)"),
              std::string::npos) << log;
    EXPECT_FALSE(fs::exists(dir + "/array/summary.csv")) << "an array task does not merge";
  }
  ASSERT_EQ(test::run(pinch + " batch " + manifest + " -o " + dir + "/array --merge", &log), 2) << log;
  for (const auto& e : fs::directory_iterator(dir + "/plain")) {
    SCOPED_TRACE(e.path().string());
    EXPECT_EQ(core::read_file(e.path().string()), core::read_file(dir + "/array/" + e.path().filename().string()));
  }
  EXPECT_NE(test::run("SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=3 " + pinch + " batch " + manifest + " -o " + dir + "/bad", &log), 0);
  EXPECT_NE(log.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << log;
}
