// pinch batch: a manifest's jobs shared out over MPI ranks (mpirun) and Slurm array tasks, one shard each, resumed
// after an interruption, and merged into one summary in the manifest's order.
#define OMPI_SKIP_MPICXX 1  // the C API only: MPI's C++ bindings are deprecated and need their own library
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "batch_job.h"
#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/batch_manifest.h"
#include "pinch/io/sha256.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
namespace fs = std::filesystem;

struct Opts {
  std::string manifest, output;
  int threads = 0;
  bool merge_only = false;
};

// who this process is among all the workers: MPI ranks (when mpirun started it) within Slurm array tasks
struct Worker {
  int index = 0, count = 1;
  bool mpi = false;
};

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

Worker start_worker() {
  Worker w;
  int rank = 0, size = 1;
  // MPI only under a launcher: a plain run needs no MPI runtime
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK")) {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    w.mpi = true;
  }
  const int task = env_int("SLURM_ARRAY_TASK_ID", 0) - env_int("SLURM_ARRAY_TASK_MIN", 0);
  const int tasks = std::getenv("SLURM_ARRAY_TASK_ID") ? env_int("SLURM_ARRAY_TASK_COUNT", 1) : 1;
  if (tasks < 1 || task < 0 || task >= tasks) throw core::InputError("", "SLURM_ARRAY_TASK_ID", "outside the array's task count");
  w.index = task * size + rank;
  w.count = tasks * size;
  return w;
}

std::string record_path(const std::string& dir, const io::BatchJob& j) { return dir + "/" + j.name + ".job.json"; }
std::string shard_path(const std::string& dir, const io::BatchJob& j) { return dir + "/" + j.name + ".h5"; }

// done: its record is there for the same inputs, without an error, and the shard it names has the checksum it recorded
bool already_done(const std::string& dir, const io::BatchJob& j, const std::string& inputs_sha256) {
  std::error_code ec;
  if (!fs::is_regular_file(record_path(dir, j), ec)) return false;
  try {
    const auto r = nlohmann::json::parse(core::read_file(record_path(dir, j)));
    if (r.at("inputs_sha256") != inputs_sha256) return false;
    if (r.contains("error")) return false;  // a failed job is tried again: the fix may be in Pinch, not the input
    return fs::is_regular_file(shard_path(dir, j), ec) && r.at("shard_sha256") == io::sha256_file(shard_path(dir, j));
  } catch (const std::exception&) {
    return false;  // a damaged record: the job runs again
  }
}

void run_mine(const io::BatchManifest& m, const Opts& o, const Worker& w) {
  for (std::size_t i = 0; i < m.jobs.size(); ++i) {
    if (static_cast<int>(i % w.count) != w.index) continue;
    const io::BatchJob& j = m.jobs[i];
    const std::string inputs = job_inputs_sha256(j);  // reads every input file once
    if (already_done(o.output, j, inputs)) {
      std::printf("job         %s: done before, checksums verified; skipped\n", j.name.c_str());
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const nlohmann::json record = run_batch_job(j, inputs, shard_path(o.output, j), o.threads);
    core::write_file_atomically(record_path(o.output, j), record.dump(1) + "\n");  // last: the job counts as done
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (record.contains("error"))
      std::printf("job         %s: failed in %.1f s: %s\n", j.name.c_str(), s, record["error"].get<std::string>().c_str());
    else
      std::printf("job         %s (worker %d of %d): %d samples, %d robust, %d valid options in %d piles, %d of %d picks held; %.1f s\n",
                  j.name.c_str(), w.index, w.count, record["samples"].get<int>(), record["robust"].get<int>(),
                  record["valid_options"].get<int>(), record["piles"].get<int>(), record["held"].get<int>(), record["picks"].get<int>(), s);
    std::fflush(stdout);
  }
}

// the summary in the manifest's order from the records, whoever wrote them: the failed jobs' count, or -1 when some
// job has no record yet
int merge(const io::BatchManifest& m, const Opts& o) {
  std::ostringstream c;
  c << "# pinch batch summary of " << m.file << " (" << m.jobs.size() << " jobs); shards are grasp databases NAME.h5 in this "
       "folder; options and picks: each pile rated with the job's top 10 % by Q, its best option picked in Bullet\n";
  c << "name,part,gripper,skeleton,units,samples,with_contacts,robust,selected,piles,valid_options,picks,held,shard_sha256,error\n";
  int failed = 0;
  for (const io::BatchJob& j : m.jobs) {
    std::error_code ec;
    if (!fs::is_regular_file(record_path(o.output, j), ec)) return -1;
    const auto r = nlohmann::json::parse(core::read_file(record_path(o.output, j)));
    auto field = [&](const char* k) { return r.contains(k) ? r[k].dump() : std::string(); };
    c << j.name << ',' << field("part") << ',' << field("gripper") << ',' << field("skeleton") << ',' << field("units") << ','
      << field("samples") << ',' << field("with_contacts") << ',' << field("robust") << ',' << field("selected") << ','
      << field("piles") << ',' << field("valid_options") << ',' << field("picks") << ',' << field("held") << ','
      << field("shard_sha256") << ',' << field("error") << '\n';
    failed += r.contains("error");
  }
  core::write_file_atomically(o.output + "/summary.csv", c.str());
  std::printf("summary     %s/summary.csv: %zu jobs, %d failed\n", o.output.c_str(), m.jobs.size(), failed);
  return failed;
}

void run_batch(const Opts& o) {
  const io::BatchManifest m = io::read_batch_manifest(o.manifest);  // all of it checked before anything is written
  const Worker w = start_worker();
  fs::create_directories(o.output);
  if (!o.merge_only) run_mine(m, o, w);
  if (w.mpi) MPI_Barrier(MPI_COMM_WORLD);
  const bool array_task = std::getenv("SLURM_ARRAY_TASK_ID") != nullptr && !o.merge_only;
  const int failed = w.index == 0 && !array_task ? merge(m, o) : 0;
  if (array_task && w.index == 0) std::printf("summary     after every task: pinch batch %s -o %s --merge\n", o.manifest.c_str(), o.output.c_str());
  if (w.mpi) MPI_Finalize();
  if (failed < 0) throw core::InputError(o.manifest, "jobs", "some jobs have no record in " + o.output + " yet: run their tasks first");
  // every other job is done and merged; the exit says that some were not
  if (failed > 0) throw core::InputError(o.manifest, "jobs", std::to_string(failed) + " job(s) failed: their errors are in " + o.output + "/summary.csv");
}
}  // namespace

void add_batch(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("batch", "Run a manifest's jobs (generate, select, piles, picks) into shards, over MPI ranks and "
                                               "Slurm array tasks; resumes, merges deterministically");
  sub->add_option("manifest", o->manifest, "batch manifest JSON (pinch-batch)")->required();
  sub->add_option("--output,-o", o->output, "folder of the shards (NAME.h5), their records and summary.csv")->required();
  sub->add_option("--threads,-j", o->threads, "worker threads per process (0: all cores; 1 under mpirun -np CORES)");
  sub->add_flag("--merge", o->merge_only, "only merge the records into summary.csv (after a Slurm array)");
  sub->callback([o] { run_batch(*o); });
}

}  // namespace pinch::cli
