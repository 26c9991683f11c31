// One batch job, start to end (batch_job.h).
#include "batch_job.h"

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/error.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/score.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "pinch/io/mesh_import.h"
#include "pinch/io/sha256.h"

namespace pinch::cli {

std::string job_inputs_sha256(const io::BatchJob& job) {
  std::string all = job.job_json + "\n" + io::sha256_file(job.part) + "\n" + io::sha256_file(job.gripper) + "\n";
  all += job.skeleton.empty() ? "suggest" : io::sha256_file(job.skeleton);
  return io::sha256_hex(all);
}

namespace {
struct PileFigures {
  int options = 0, picks = 0, held = 0;
};

// the job's piles rated with its top 10 %, and each pile's best option picked when asked
PileFigures rate_piles(const io::BatchJob& job, const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                       const std::vector<Eigen::Isometry3d>& top) {
  PileFigures f;
  const bin_picking::PartPileModels models(part, skeleton);
  const bin_picking::PileModel& model = models.model;
  for (int p = 0; p < job.piles; ++p) {
    core::PileSpec spec;
    spec.count = job.count;
    spec.seed = job.seed + static_cast<unsigned>(p);
    const core::Pile pile = bin_picking::simulate_pile(model, spec);
    const collide::SceneCollider scene(models.surface(), pile.poses, gripper, pile.spec.walls);
    const bin_picking::PileRating r = bin_picking::evaluate_pile(scene, pile, top);
    f.options += r.valid_options();
    if (!job.picks || r.ranked.empty()) continue;
    const auto& best = r.ranked[0];
    const auto pick = bin_picking::simulate_pick(model, pile, best.part, pile.poses[best.part] * top[best.best], gripper, {});
    ++f.picks;
    f.held += pick.outcome == bin_picking::PickOutcome::kSuccess;
  }
  return f;
}
}  // namespace

nlohmann::json run_batch_job(const io::BatchJob& job, const std::string& inputs_sha256, const std::string& shard, int threads) {
  nlohmann::json record{{"format", "pinch-batch-job"}, {"version", 1}, {"name", job.name}, {"inputs_sha256", inputs_sha256},
                        {"part", job.part}, {"gripper", job.gripper}, {"skeleton", job.skeleton.empty() ? "suggest" : job.skeleton}};
  try {
    const core::GripperSpec gripper = describe::read_gripper_file(job.gripper);
    geom::LoadOptions load;
    load.units = io::parse_units(job.units, "units");
    load.opening_mm = gripper.max_opening;
    const geom::Part part = geom::load_part(job.part, load);
    const core::Params params = job.params_json.empty() ? core::Params{} : io::parse_params(job.params_json, job.name + " params");
    geom::SuggestOptions suggest;
    suggest.opening_mm = gripper.max_opening;
    suggest.delta_d = params.delta_d;
    const core::Skeleton skeleton = job.skeleton.empty() ? geom::suggest_skeleton(part, suggest).skeleton : io::read_skeleton(job.skeleton);
    grasp::GenerateOptions options;
    options.threads = threads;
    core::GraspSet set = grasp::generate_and_score(part, skeleton, gripper, params, options);
    io::record_inputs(set, io::units_name(part.units), skeleton, gripper, params);
    io::write_grasp_db(shard, set);
    std::vector<Eigen::Isometry3d> top;
    for (std::size_t i : core::top_by_quality(set, 10.0)) top.push_back(set.samples[i].pose);
    const PileFigures f = top.empty() ? PileFigures{} : rate_piles(job, part, skeleton, gripper, top);
    record.update({{"shard_sha256", io::sha256_file(shard)}, {"units", io::units_name(part.units)}, {"samples", set.samples.size()},
                   {"with_contacts", set.count(core::GraspStatus::kContacts)}, {"robust", set.scores.count(core::GraspScores::kRobust)},
                   {"selected", top.size()}, {"piles", top.empty() ? 0 : job.piles}, {"valid_options", f.options},
                   {"picks", f.picks}, {"held", f.held}});
  } catch (const core::InputError& e) {
    record["error"] = e.what();
  }
  return record;
}

}  // namespace pinch::cli
