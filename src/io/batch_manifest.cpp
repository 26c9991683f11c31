// The batch manifest's strict reader (batch_manifest.h).
#include "pinch/io/batch_manifest.h"

#include "pinch/core/pile_params.h"

#include <filesystem>
#include <set>

#include "pinch/core/pile.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"
#include "pinch/io/mesh_import.h"

namespace pinch::io {

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

bool good_name(const std::string& n) {
  if (n.empty() || n.size() > 200 || n[0] == '.') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// a path relative to the manifest's folder, which must name a file
std::string existing(JsonFields& f, const std::string& key, const fs::path& base, const std::string& file) {
  const std::string given = f.string(key);
  const fs::path p = fs::path(given).is_absolute() ? fs::path(given) : base / given;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw core::InputError(file, f.name(key), "no such file: " + p.string());
  return p.string();
}

BatchJob read_job(const json& entry, const json& defaults, const std::string& file, const fs::path& base, std::size_t i) {
  json merged = defaults;
  for (auto it = entry.begin(); it != entry.end(); ++it) merged[it.key()] = it.value();
  JsonFields f(merged, file, "jobs[" + std::to_string(i) + "]");
  BatchJob job;
  job.name = f.string("name");
  if (!good_name(job.name)) f.fail("name", "expected letters, digits, '_', '-' and '.' (it names the shard's file)");
  job.part = existing(f, "part", base, file);
  job.units = f.string_or("units", "auto");
  try {
    parse_units(job.units, "units");
  } catch (const core::InputError&) {
    f.fail("units", "expected mm, m, in or auto");
  }
  const std::string skeleton = f.string_or("skeleton", "suggest");
  if (skeleton != "suggest") job.skeleton = existing(f, "skeleton", base, file);
  job.gripper = existing(f, "gripper", base, file);
  if (f.has("params")) {
    json p = f.raw("params");
    if (!p.is_object()) f.fail("params", "expected an object with a parameters file's keys");
    p["format"] = "pinch-params", p["version"] = 1;
    job.params_json = p.dump();
    parse_params(job.params_json, file + " (" + f.name("params") + ")");
  }
  job.piles = static_cast<int>(f.has("piles") ? f.integer("piles", 0, kMaxBatchPiles) : 0);
  job.count = static_cast<int>(f.has(core::kPileCount.key) ? f.integer(core::kPileCount.key, core::kPileCount.lo, core::kPileCount.hi)
                                                             : core::PileSpec{}.count);
  job.seed = static_cast<unsigned>(f.has("seed") ? f.integer("seed", 0, 4294967295L - kMaxBatchPiles) : 1);
  job.picks = f.boolean_or("picks", false);
  f.finish();
  job.job_json = merged.dump();
  return job;
}
}  // namespace

BatchManifest read_batch_manifest(const std::string& path) {
  const json j = parse_json(core::read_file(path), path);
  JsonFields f(j, path);
  f.expect_header("pinch-batch");
  const json defaults = f.has("defaults") ? f.raw("defaults") : json::object();
  if (!defaults.is_object()) f.fail("defaults", "expected an object");
  const json& jobs = f.raw("jobs");
  if (!jobs.is_array() || jobs.empty()) f.fail("jobs", "expected a list of at least one job");
  if (jobs.size() > static_cast<std::size_t>(kMaxBatchJobs)) f.fail("jobs", "more than " + std::to_string(kMaxBatchJobs) + " jobs");
  f.finish();
  BatchManifest m;
  m.file = path;
  const fs::path base = fs::path(path).parent_path();
  std::set<std::string> names;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!jobs[i].is_object()) throw core::InputError(path, "jobs[" + std::to_string(i) + "]", "expected an object");
    m.jobs.push_back(read_job(jobs[i], defaults, path, base, i));
    if (!names.insert(m.jobs.back().name).second)
      throw core::InputError(path, "jobs[" + std::to_string(i) + "].name", "'" + m.jobs.back().name + "' names two jobs");
  }
  return m;
}

}  // namespace pinch::io
