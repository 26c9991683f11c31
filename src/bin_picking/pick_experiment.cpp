// Piles simulated, rated and picked in parallel, one pile per work item, outcomes in pile order (pick_experiment.h).
#include "pinch/bin_picking/pick_experiment.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <tuple>

#include "experiment_worker.h"
#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/core/parallel.h"

namespace pinch::bin_picking {

namespace {

// the evaluation with check c turned on at `value`
EvaluateOptions with_check(EvaluateOptions e, int c, double value) {
  (c == 0 ? e.lift_check : c == 1 ? e.approach_path : e.reach_cone_deg) = value;
  return e;
}

}  // namespace

PickExperimentResult run_pick_experiment(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                         const std::vector<Eigen::Isometry3d>& generated, const std::vector<Eigen::Isometry3d>& nominal,
                                         const std::vector<Eigen::Isometry3d>& predict, const PickExperimentSpec& spec,
                                         const std::function<void(std::size_t, std::size_t)>& progress) {
  const int piles = std::max(spec.piles.piles, 0);
  PickExperimentResult out;
  out.piles.resize(piles);
  std::vector<std::vector<GraspTrial>> trials(piles);
  std::atomic<int> next{0};
  std::atomic<std::size_t> done{0};
  // every set's contact patches, once: λ of each trial, and the best grasps when ranked by load
  const GraspLoads loads_g = make_grasp_loads(part, gripper, spec.epsilon, spec.pick, generated);
  const GraspLoads loads_n = make_grasp_loads(part, gripper, spec.epsilon, spec.pick, nominal);
  const GraspLoads loads_p = predict.empty() ? GraspLoads{} : make_grasp_loads(part, gripper, spec.epsilon, spec.pick, predict);
  const GraspLoads& loads_trials = predict.empty() ? loads_g : loads_p;
  auto worker = [&] {
    const ExperimentWorker w(part, skeleton);
    for (int i; (i = next++) < piles;) {
      const core::Pile pile = w.pile(spec.piles.pile, i, false);
      const collide::SceneCollider scene(w.surface(), pile.poses, gripper, spec.piles.pile.walls);
      PilePicks& o = out.piles[i];
      auto pick = [&](int p, const Eigen::Isometry3d& part_T_gripper) {
        ++o.picks;
        return simulate_pick(w.model, pile, p, pile.poses[p] * part_T_gripper, gripper, spec.pick).outcome;
      };
      o.seed = pile.spec.seed;
      EvaluateOptions eval = spec.piles.evaluate, eval_n = eval;
      if (spec.plan_for_hold) {
        eval = planned_for_hold(eval, &loads_g, spec.checks[0], spec.checks[2]);
        eval_n = planned_for_hold(eval_n, &loads_n, spec.checks[0], spec.checks[2]);
      } else if (spec.rank_by_load) {
        eval.loads = &loads_g, eval_n.loads = &loads_n;
      }
      const PileRating g = evaluate_pile(scene, pile, generated, eval), n = evaluate_pile(scene, pile, nominal, eval_n);
      o.options_generated = g.valid_options();
      o.options_nominal = n.valid_options();
      // every option of {G} picked with its best grasp, from the pile as it lies
      std::map<std::pair<int, int>, PickOutcome> picked;  // (part, grasp of {G})
      auto pick_generated = [&](int p, int grasp) {
        auto it = picked.find({p, grasp});
        if (it == picked.end()) it = picked.emplace(std::make_pair(p, grasp), pick(p, generated[grasp])).first;
        return it->second;
      };
      for (const CandidateRating& option : g.ranked) {
        ++o.option_picks;
        o.option_successes += pick_generated(option.part, option.best) == PickOutcome::kSuccess;
      }
      if (!g.ranked.empty()) {
        o.outcome_generated = pick_generated(g.ranked[0].part, g.ranked[0].best);
        o.best_generated = o.outcome_generated == PickOutcome::kSuccess;
      }
      if (!n.ranked.empty()) {
        o.outcome_nominal = pick(n.ranked[0].part, nominal[n.ranked[0].best]);
        o.best_nominal = o.outcome_nominal == PickOutcome::kSuccess;
      }
      for (int c = 0; c < static_cast<int>(kCheckNames.size()); ++c) {
        const PileRating checked = evaluate_pile(scene, pile, generated, with_check(eval, c, spec.checks[c]));
        CheckEffect& e = o.checks[c];
        for (const CandidateRating& option : g.ranked) {
          const bool kept = std::any_of(checked.ranked.begin(), checked.ranked.end(), [&](const CandidateRating& k) { return k.part == option.part; });
          const bool held = pick_generated(option.part, option.best) == PickOutcome::kSuccess;
          (kept ? e.kept : e.removed) += 1;
          (kept ? e.kept_succeeded : e.removed_succeeded) += held;
        }
        if (!checked.ranked.empty())
          e.best = pick_generated(checked.ranked[0].part, checked.ranked[0].best) == PickOutcome::kSuccess;
      }
      // the prediction set's free grasps over every option, in the set's order, picked at even steps through it;
      // when it is {G}, the picks above count and the rest are spread over the grasps not yet picked
      const bool own = predict.empty();
      EvaluateOptions eval_p = eval;
      if (spec.rank_by_load || spec.plan_for_hold) eval_p.loads = &loads_p;
      const PileRating p = own ? g : evaluate_pile(scene, pile, predict, eval_p);
      std::vector<std::pair<int, int>> free;  // (grasp, part)
      for (const CandidateRating& option : p.ranked)
        for (int grasp : option.free_grasps)
          if (!(own && picked.count({option.part, grasp}))) free.emplace_back(grasp, option.part);
      std::sort(free.begin(), free.end());
      std::vector<GraspTrial>& mine = trials[i];
      if (own)
        for (const auto& [key, outcome] : picked) mine.push_back({i, key.first, key.second, outcome});
      const std::size_t wanted = static_cast<std::size_t>(std::max(spec.picks_per_pile, 0));
      const std::size_t k_max = std::min(wanted > mine.size() ? wanted - mine.size() : 0, free.size());
      for (std::size_t k = 0; k < k_max; ++k) {
        const auto [grasp, at] = free[(2 * k + 1) * free.size() / (2 * k_max)];
        mine.push_back({i, at, grasp, pick(at, (own ? generated : predict)[grasp])});
      }
      PickSpec other = spec.pick;
      other.engine = spec.pick.engine == PickEngine::kBullet ? PickEngine::kMujoco : PickEngine::kBullet;
      for (GraspTrial& t : mine) {
        t.lambda = loads_trials.in_pile(t.grasp, pile.poses[t.part].linear()).lambda;
        if (!spec.both_engines) continue;
        const Eigen::Isometry3d& part_T_gripper = (own ? generated : predict)[t.grasp];
        t.other = static_cast<int>(simulate_pick(w.model, pile, t.part, pile.poses[t.part] * part_T_gripper, gripper, other).outcome);
        ++o.picks;
      }
      std::sort(mine.begin(), mine.end(), [](const GraspTrial& x, const GraspTrial& y) {
        return std::tie(x.grasp, x.part) < std::tie(y.grasp, y.part);
      });
      if (i < spec.clear_piles) {
        ClearSpec cs;
        cs.evaluate = eval;
        cs.pick = spec.pick;
        cs.max_failures_in_a_row = spec.max_failures_in_a_row;
        o.cleared = true;
        o.clear_generated = clear_bin(w.model, w.surface(), pile, generated, gripper, cs);
        cs.evaluate = eval_n;
        o.clear_nominal = clear_bin(w.model, w.surface(), pile, nominal, gripper, cs);
        o.picks += static_cast<int>(o.clear_generated.attempts.size() + o.clear_nominal.attempts.size());
      }
      const std::size_t d = ++done;
      if (progress) progress(d, piles);
    }
  };
  core::run_workers(spec.piles.threads, static_cast<std::size_t>(piles), worker);
  for (auto& t : trials) out.trials.insert(out.trials.end(), t.begin(), t.end());
  return out;
}

PickExperimentSummary summarize(const PickExperimentResult& r,
                                const std::vector<std::pair<std::string, std::vector<double>>>& scores) {
  PickExperimentSummary s;
  int g_options = 0, g_held = 0, n_options = 0, n_held = 0, picks = 0, held = 0;
  std::vector<double> clear_g, clear_n;
  std::array<int, 3> best_options{}, best_held{};
  for (const PilePicks& p : r.piles) {
    if (p.best_generated >= 0) ++g_options, g_held += p.best_generated;
    if (p.best_nominal >= 0) ++n_options, n_held += p.best_nominal;
    if (p.best_generated >= 0 && p.best_nominal >= 0) {
      s.generated_only += p.best_generated == 1 && p.best_nominal == 0;
      s.nominal_only += p.best_generated == 0 && p.best_nominal == 1;
    }
    picks += p.option_picks;
    held += p.option_successes;
    for (std::size_t c = 0; c < s.checks.size(); ++c) {
      const CheckEffect& e = p.checks[c];
      s.checks[c].removed += e.removed, s.checks[c].removed_succeeded += e.removed_succeeded;
      s.checks[c].kept += e.kept, s.checks[c].kept_succeeded += e.kept_succeeded;
      if (e.best >= 0) ++best_options[c], best_held[c] += e.best;
    }
    if (p.cleared) clear_g.push_back(p.clear_generated.cleared_share()), clear_n.push_back(p.clear_nominal.cleared_share());
  }
  s.success_generated = wilson_share(g_held, g_options);
  s.success_nominal = wilson_share(n_held, n_options);
  s.mcnemar_p = mcnemar_exact_p(s.generated_only, s.nominal_only);
  s.option_success = wilson_share(held, picks);
  for (std::size_t c = 0; c < s.checks.size(); ++c) s.checks[c].best = wilson_share(best_held[c], best_options[c]);
  if (clear_g.size() >= 2) s.clearance = paired_t_test(clear_g, clear_n);
  std::vector<double> won;
  std::vector<bool> success;
  for (const GraspTrial& t : r.trials) {
    success.push_back(t.outcome == PickOutcome::kSuccess);
    won.push_back(success.back() ? 1.0 : 0.0);
    ++s.trial_outcomes[static_cast<int>(t.outcome)];
  }
  s.trial_success = wilson_share(s.trial_outcomes[0], static_cast<int>(r.trials.size()));
  // each score per trial: the grasps' scores, and λ for the part as it lay (a score of the trial, not of the grasp)
  std::vector<std::pair<std::string, std::vector<double>>> per_trial;
  for (const auto& [name, score] : scores) {
    std::vector<double> x;
    for (const GraspTrial& t : r.trials) x.push_back(score[t.grasp]);
    per_trial.emplace_back(name, std::move(x));
  }
  per_trial.emplace_back("lambda_pile", std::vector<double>{});
  for (const GraspTrial& t : r.trials) per_trial.back().second.push_back(t.lambda);
  auto predictors = [&](const std::vector<bool>& held, const std::vector<double>& held01) {
    std::vector<PickExperimentSummary::Predictor> out;
    for (const auto& [name, x] : per_trial) out.push_back({name, roc_auc(x, held), spearman_rho(x, held01)});
    return out;
  };
  s.predictors = predictors(success, won);
  // the other engine's labels, when every trial has one: agreement, κ, and each measure again
  std::vector<bool> other;
  std::vector<double> other_won;
  for (const GraspTrial& t : r.trials)
    if (t.other >= 0) other.push_back(t.other == static_cast<int>(PickOutcome::kSuccess)), other_won.push_back(other.back());
  if (!other.empty() && other.size() == r.trials.size()) {
    s.both_picked = static_cast<int>(other.size());
    for (std::size_t k = 0; k < other.size(); ++k) s.engines_agree += success[k] == other[k];
    s.kappa = cohen_kappa(success, other);
    s.predictors_other = predictors(other, other_won);
  }
  return s;
}

}  // namespace pinch::bin_picking
