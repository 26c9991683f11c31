// One job of `pinch batch`: its shard (the grasp database), and its record: what the summary lists of it.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "pinch/io/batch_manifest.h"

namespace pinch::cli {

/// The digest that decides whether a job is done: its entry as written and the SHA-256 of every file it reads.
std::string job_inputs_sha256(const io::BatchJob& job);

/// Generates and scores the job's grasps into `shard` (HDF5, atomic), selects the top 10 %, rates `piles` piles
/// with them and with `picks` picks each pile's best option in Bullet. The record carries no times, so that it is
/// the same bytes however the jobs were shared out. A job's bad input is its record's "error", not an exception.
/// `inputs_sha256` is job_inputs_sha256(job), which the caller has checked the old record against.
nlohmann::json run_batch_job(const io::BatchJob& job, const std::string& inputs_sha256, const std::string& shard, int threads);

}  // namespace pinch::cli
