// The batch manifest: a list of jobs (part, skeleton or a suggestion, gripper, parameters, piles, picks) for
// `pinch batch`, read strictly; paths are relative to the manifest's folder.
#pragma once
#include <string>
#include <vector>

namespace pinch::io {

inline constexpr int kMaxBatchJobs = 100000;
inline constexpr int kMaxBatchPiles = 1000;

struct BatchJob {
  std::string name;            ///< the shard's file name: letters, digits, '_', '-', '.'
  std::string part, units = "auto";
  std::string skeleton;        ///< empty: suggested (pinch suggest-skeleton)
  std::string gripper;
  std::string params_json;     ///< a parameters file's text (checked by its reader); Table I when the job gives none
  int piles = 0, count = 25;   ///< piles simulated and rated with the job's top 10 %, parts in each
  unsigned seed = 1;           ///< pile p uses seed + p
  bool picks = false;          ///< each pile's best option is picked in Bullet
  std::string job_json;        ///< the job's entry as written, for the resume checksum
};

struct BatchManifest {
  std::string file;
  std::vector<BatchJob> jobs;  ///< in the manifest's order: the summary's order
};

/// {"format": "pinch-batch", "version": 1, "defaults": {...}, "jobs": [{...}, ...]}; each job's keys (name, part,
/// units, skeleton ("suggest" or a file), gripper, params, piles, count, seed, picks) fall back on "defaults".
/// Throws InputError(path, "jobs[i].field", why); every named file must exist.
BatchManifest read_batch_manifest(const std::string& path);

}  // namespace pinch::io
