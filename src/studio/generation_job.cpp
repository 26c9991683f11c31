// The work of the studio's Generate button: generate and score on a Job's thread, streaming preview glyphs.
#include "generation_job.h"

#include <chrono>
#include <cmath>

#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"

namespace pinch::studio {

Job<core::GraspSet>::Work generation_work(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                          const core::Params& params, std::shared_ptr<GenerationPreview> preview) {
  preview->update([](io::GraspSelection& p) { p = {}, p.rule = "being generated"; });
  return [part, skeleton, gripper, params, preview](JobControl& control) {
    const auto started = std::chrono::steady_clock::now();
    control.stage = "sampling";
    grasp::GenerateOptions o;
    o.cancel = &control.cancelled;
    o.progress = [&control](std::size_t d, std::size_t t) { control.progress = double(d) / double(2 * t); };
    o.on_evaluated = [&preview](const core::GraspSample& g, double q) {
      preview->update([&](io::GraspSelection& p) {
        if (!std::isnan(q) && !(q > 0)) return;
        core::SelectedGrasp s;  // the preview's glyph: q, or 0 while not yet scored
        s.index = g.index, s.pose = g.pose;
        s.q = s.r = s.Q = std::isnan(q) ? 0.0 : q;
        p.grasps.push_back(s);
      });
    };
    core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, params, o);
    io::record_inputs(set, io::units_name(part.units), skeleton, gripper, params);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (seconds > 0) control.rate = double(set.samples.size()) / seconds;
    control.stage = "quality";
    preview->update([](io::GraspSelection& p) { p.grasps.clear(); });  // from here on: the stable ones, as scored
    o.progress = [&control](std::size_t d, std::size_t t) { control.progress = double(t + d) / double(2 * t); };
    grasp::score_grasps(set, params, o);
    set.scores.columns.emplace_back("lambda_patch", grasp::lambda_patch(part, gripper, params, set, o.threads));
    return set;
  };
}

}  // namespace pinch::studio
