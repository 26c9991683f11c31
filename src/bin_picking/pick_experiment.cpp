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
  if (c == 3) e.closing_check = value > 0.0;
  else (c == 0 ? e.lift_check : c == 1 ? e.approach_path : e.reach_cone_deg) = value;
  return e;
}

}  // namespace

namespace {
// what every pile of the experiment shares: the sets and their contact patches
struct Sets {
  const core::GripperSpec& gripper;
  const std::vector<Eigen::Isometry3d>&generated, &nominal, &predict;
  const PickExperimentSpec& spec;
  GraspLoads loads_g, loads_n, loads_p;
  const GraspLoads& loads_trials() const { return predict.empty() ? loads_g : loads_p; }
};

// one pile of the experiment, in its stages: rate, pick the options, the checks, the prediction set's trials,
// the other engine, clearing
class PileTrial {
 public:
  PileTrial(const Sets& sets, const ExperimentWorker& w, int i, PilePicks& o, std::vector<GraspTrial>& mine)
      : s_(sets), spec_(sets.spec), w_(w), i_(i), pile_(w.pile(spec_.piles.pile, i, false)),
        scene_(w.surface(), pile_.poses, sets.gripper, spec_.piles.pile.walls), o_(o), mine_(mine) {
    o_.seed = pile_.spec.seed;
  }
  void run() {
    rate();
    pick_options();
    for (int c = 0; c < static_cast<int>(kCheckNames.size()); ++c) check(c);
    prediction_trials();
    other_engine();
    if (i_ < spec_.clear_piles) clear();
  }

 private:
  PickOutcome pick(int p, const Eigen::Isometry3d& part_T_gripper) {
    ++o_.picks;
    return simulate_pick(w_.model, pile_, p, pile_.poses[p] * part_T_gripper, s_.gripper, spec_.pick).outcome;
  }
  // a grasp of {G} on a part, as sampled or turned, is picked once, however many stages ask for it
  PickOutcome pick_generated(const CandidateRating& option, int grasp) {
    const Eigen::Isometry3d pose = option.part_T_gripper(grasp, s_.generated);
    const auto key = std::make_tuple(option.part, grasp, option.is_turned(grasp));
    auto it = picked_.find(key);
    if (it == picked_.end()) it = picked_.emplace(key, Picked{pick(option.part, pose), pose}).first;
    return it->second.outcome;
  }
  void rate() {
    eval_ = spec_.piles.evaluate, eval_n_ = eval_;
    if (spec_.plan_for_hold) {
      eval_ = planned_for_hold(eval_, &s_.loads_g, spec_.checks[0], spec_.checks[2], spec_.checks[1]);
      eval_n_ = planned_for_hold(eval_n_, &s_.loads_n, spec_.checks[0], spec_.checks[2], spec_.checks[1]);
    } else if (spec_.rank_by_load) {
      eval_.loads = &s_.loads_g, eval_n_.loads = &s_.loads_n;
    }
    g_ = evaluate_pile(scene_, pile_, s_.generated, eval_);
    n_ = evaluate_pile(scene_, pile_, s_.nominal, eval_n_);
    o_.options_generated = g_.valid_options();
    o_.options_nominal = n_.valid_options();
  }
  // every option of {G} picked with its best grasp, from the pile as it lies; and {N}'s best option
  void pick_options() {
    for (const CandidateRating& option : g_.ranked) {
      ++o_.option_picks;
      o_.option_successes += pick_generated(option, option.best) == PickOutcome::kSuccess;
    }
    if (!g_.ranked.empty()) {
      o_.outcome_generated = pick_generated(g_.ranked[0], g_.ranked[0].best);
      o_.best_generated = o_.outcome_generated == PickOutcome::kSuccess;
    }
    if (!n_.ranked.empty()) {
      o_.outcome_nominal = pick(n_.ranked[0].part, n_.ranked[0].part_T_gripper(n_.ranked[0].best, s_.nominal));
      o_.best_nominal = o_.outcome_nominal == PickOutcome::kSuccess;
    }
  }
  // the evaluation with check c turned on at its setting: which options it removes, and whether they held
  void check(int c) {
    const PileRating checked = evaluate_pile(scene_, pile_, s_.generated, with_check(eval_, c, spec_.checks[c]));
    CheckEffect& e = o_.checks[c];
    for (const CandidateRating& option : g_.ranked) {
      const bool kept = std::any_of(checked.ranked.begin(), checked.ranked.end(), [&](const CandidateRating& k) { return k.part == option.part; });
      const bool held = pick_generated(option, option.best) == PickOutcome::kSuccess;
      (kept ? e.kept : e.removed) += 1;
      (kept ? e.kept_succeeded : e.removed_succeeded) += held;
    }
    if (!checked.ranked.empty()) e.best = pick_generated(checked.ranked[0], checked.ranked[0].best) == PickOutcome::kSuccess;
  }
  // the prediction set's free grasps over every option, in the set's order, picked at even steps through it;
  // when it is {G}, the picks above count and the rest are spread over the grasps not yet picked
  void prediction_trials() {
    const bool own = s_.predict.empty();
    EvaluateOptions eval_p = eval_;
    if (spec_.rank_by_load || spec_.plan_for_hold) eval_p.loads = &s_.loads_p;
    const PileRating p = own ? g_ : evaluate_pile(scene_, pile_, s_.predict, eval_p);
    std::vector<std::tuple<int, int, const CandidateRating*>> free;  // (grasp, part, its option)
    for (const CandidateRating& option : p.ranked)
      for (int grasp : option.free_grasps)
        if (!(own && picked_.count(std::make_tuple(option.part, grasp, option.is_turned(grasp)))))
          free.emplace_back(grasp, option.part, &option);
    std::sort(free.begin(), free.end());
    if (own)
      for (const auto& [key, picked] : picked_)
        mine_.push_back({i_, std::get<0>(key), std::get<1>(key), picked.outcome, 0.0, -1, std::get<2>(key), picked.pose});
    const std::size_t wanted = static_cast<std::size_t>(std::max(spec_.picks_per_pile, 0));
    const std::size_t k_max = std::min(wanted > mine_.size() ? wanted - mine_.size() : 0, free.size());
    for (std::size_t k = 0; k < k_max; ++k) {
      const auto [grasp, at, option] = free[(2 * k + 1) * free.size() / (2 * k_max)];
      const Eigen::Isometry3d pose = option->part_T_gripper(grasp, trial_set());
      mine_.push_back({i_, at, grasp, pick(at, pose), 0.0, -1, option->is_turned(grasp), pose});
    }
  }
  const std::vector<Eigen::Isometry3d>& trial_set() const { return s_.predict.empty() ? s_.generated : s_.predict; }
  // each trial's λ as the part lies, and with both engines its outcome in the other one
  void other_engine() {
    PickSpec other = spec_.pick;
    other.engine = spec_.pick.engine == PickEngine::kBullet ? PickEngine::kMujoco : PickEngine::kBullet;
    for (GraspTrial& t : mine_) {
      const GraspLoads& loads = s_.loads_trials();
      const Eigen::Matrix3d& R = pile_.poses[t.part].linear();
      t.lambda = (t.turned ? loads.in_pile(loads.line_at(t.part_T_gripper), R) : loads.in_pile(t.grasp, R)).lambda;
      if (!spec_.both_engines) continue;
      t.other = static_cast<int>(simulate_pick(w_.model, pile_, t.part, pile_.poses[t.part] * t.part_T_gripper, s_.gripper, other).outcome);
      ++o_.picks;
    }
    std::sort(mine_.begin(), mine_.end(),
              [](const GraspTrial& x, const GraspTrial& y) { return std::tie(x.grasp, x.part) < std::tie(y.grasp, y.part); });
  }
  void clear() {
    ClearSpec cs;
    cs.evaluate = eval_;
    cs.pick = spec_.pick;
    cs.max_failures_in_a_row = spec_.max_failures_in_a_row;
    o_.cleared = true;
    o_.clear_generated = clear_bin(w_.model, w_.surface(), pile_, s_.generated, s_.gripper, cs);
    cs.evaluate = eval_n_;
    o_.clear_nominal = clear_bin(w_.model, w_.surface(), pile_, s_.nominal, s_.gripper, cs);
    o_.picks += static_cast<int>(o_.clear_generated.attempts.size() + o_.clear_nominal.attempts.size());
  }

  const Sets& s_;
  const PickExperimentSpec& spec_;
  const ExperimentWorker& w_;
  const int i_;
  const core::Pile pile_;
  const collide::SceneCollider scene_;
  PilePicks& o_;
  std::vector<GraspTrial>& mine_;
  EvaluateOptions eval_, eval_n_;
  PileRating g_, n_;
  struct Picked {
    PickOutcome outcome;
    Eigen::Isometry3d pose;
  };
  std::map<std::tuple<int, int, bool>, Picked> picked_;  // (part, grasp of {G}, turned)
};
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
  const Sets sets{gripper, generated, nominal, predict, spec,
                  make_grasp_loads(part, gripper, spec.epsilon, spec.pick, generated),
                  make_grasp_loads(part, gripper, spec.epsilon, spec.pick, nominal),
                  predict.empty() ? GraspLoads{} : make_grasp_loads(part, gripper, spec.epsilon, spec.pick, predict)};
  auto worker = [&] {
    const ExperimentWorker w(part, skeleton);
    for (int i; (i = next++) < piles;) {
      PileTrial(sets, w, i, out.piles[i], trials[i]).run();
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
  std::array<int, kChecks> best_options{}, best_held{};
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
