// Parallel stability scoring followed by robustness and Q.
#include "pinch/grasp/score.h"

#include <chrono>
#include <cstdint>
#include <thread>

#include "pinch/core/parallel.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/hold_probability.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/measures.h"
#include "pinch/grasp/quality.h"
#include "pinch/grasp/robustness.h"

namespace pinch::grasp {

void score_grasps(core::GraspSet& set, const core::Params& params, const GenerateOptions& options, PhaseTimes* times) {
  using Clock = std::chrono::steady_clock;
  core::GraspScores& s = set.scores;
  const std::size_t n = set.samples.size();
  s.q.assign(n, 0.0);
  s.reason.assign(n, static_cast<std::uint8_t>(QualityReason::kNotEvaluated));
  s.flags.assign(n, 0);
  s.mu = params.mu;
  s.cone_edges = params.cone_edges;
  s.torque_scale = set.max_radius;
  s.alpha = params.alpha;
  s.rho = params.rho;
  s.method = params.quality_method;
  QualityModel model{params.mu, params.cone_edges, set.max_radius, set.centre_of_mass};
  const LoadModel load = load_model(set, params);
  s.lambda.assign(n, 0.0);
  s.binding.assign(n, static_cast<std::uint8_t>(BindingLimit::kNone));
  s.density = params.density;
  s.grip_force = params.grip_force;
  s.lift_acceleration = params.lift_acceleration;
  s.pad_radius = load.pad_radius;
  s.mass = load.mass;

  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i)
    if (set.samples[i].status == core::GraspStatus::kContacts) todo.push_back(i);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::atomic<std::int64_t> quality_ns{0};
  const auto fallbacks_before = epsilon_support_counts().fallbacks;
  auto worker = [&] {
    const auto t0 = Clock::now();
    for (std::size_t k; !stop && (k = next++) < todo.size();) {
      if (options.cancel && options.cancel->load()) { stop = true; break; }
      const std::size_t i = todo[k];
      const auto& g = set.samples[i];
      QualityModel local = model;
      local.tangent_reference = g.pose.linear().col(2);  // the approach direction a
      const auto wrenches = contact_wrenches(set.contacts.data() + g.contact_begin, g.contact_count, local);
      const Quality q = params.quality_method == core::QualityMethod::kQhull ? epsilon_qhull(wrenches) : epsilon_support(wrenches);
      s.q[i] = q.q;
      s.reason[i] = static_cast<std::uint8_t>(q.reason);
      if (q.q > 0.0) s.flags[i] |= core::GraspScores::kStable;
      const LoadResistance lr = load_resistance(set.contacts.data() + g.contact_begin, g.contact_count, g.pose, {},
                                                straight_down_gravity(g.pose), load);
      s.lambda[i] = lr.lambda;
      s.binding[i] = static_cast<std::uint8_t>(lr.binding);
      if (options.on_evaluated) options.on_evaluated(g, q.q);
      const std::size_t d = ++done;
      if (options.progress && (d % 64 == 0 || d == todo.size())) options.progress(d, todo.size());
    }
    quality_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
  };
  core::run_workers(options.threads, todo.size(), worker);
  if (stop) throw Cancelled();
  const auto t1 = Clock::now();
  score_robustness(set.grid, set.samples, params.rho, params.alpha, s);
  s.columns.clear();
  for (const Measure& m : measures())
    if (m.compute) s.columns.emplace_back(m.name, m.compute(set, params));
  if (times) {
    times->quality += 1e-9 * double(quality_ns.load());
    times->robustness += std::chrono::duration<double>(Clock::now() - t1).count();
    // other threads' calls can land in this count too; the CLI scores one set at a time
    times->epsilon_fallbacks += epsilon_support_counts().fallbacks - fallbacks_before;
  }
}

core::GraspSet generate_and_score(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                  const core::Params& params, const GenerateOptions& options) {
  core::GraspSet set = generate_grasps(part, skeleton, gripper, params, options);
  score_grasps(set, params, options);
  set.scores.columns.emplace_back("lambda_patch", lambda_patch(part, gripper, params, set, options.threads));
  if (params.draws > 0) set.scores.columns.emplace_back("p_hold", hold_probability(part, gripper, params, set, options));
  return set;
}

}  // namespace pinch::grasp
