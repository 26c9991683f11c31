// The pick experiment's table and files (experiment_picks.h).
#include "experiment_picks.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pinch/bin_picking/pick_param_table.h"
#include "pinch/core/atomic_file.h"
#include "grasp_sets.h"
#include "plan_flag.h"
#include "progress.h"

namespace pinch::cli {

namespace {

nlohmann::json estimate_json(const bin_picking::Estimate& e) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"value", number(e.value)}, {"ci95", {number(e.lo), number(e.hi)}}, {"n", e.n}};
}

std::string shown(const bin_picking::Estimate& e, bool percent) {
  if (!std::isfinite(e.value)) return "n/a (n = " + std::to_string(e.n) + ")";
  const double k = percent ? 100.0 : 1.0;
  char s[96];
  std::snprintf(s, sizeof s, percent ? "%.1f %% [%.1f, %.1f]" : "%.3f [%.3f, %.3f]", k * e.value, k * e.lo, k * e.hi);
  return s;
}

std::string header(const geom::Part& part, const PickExperimentArgs& a, std::size_t g, std::size_t n, std::size_t p) {
  const auto& s = a.spec;
  std::ostringstream h;
  h << "# pinch experiment --picks: part " << part.file << " (sha256 " << part.sha256 << "), grasps " << a.grasps_path << " (" << g
    << "), nominal " << a.nominal_path << " (" << n << "), prediction set " << a.predict_path << " (" << p << "), piles "
    << s.piles.piles << " x " << s.piles.pile.count << " parts from seed " << s.piles.pile.seed << ", candidates "
    << s.piles.evaluate.candidates << ", picks_per_pile " << s.picks_per_pile << ", clear_piles " << s.clear_piles
    << ", max_failures_in_a_row " << s.max_failures_in_a_row << ", checks lift_check " << s.checks[0] << " mm approach_path "
    << s.checks[1] << " mm reach_cone " << s.checks[2] << " deg closing_check " << s.checks[3] << ", option's grasp "
    << (s.rank_by_load || s.plan_for_hold ? "largest lambda as it lies" : "first free in set order") << ", "
    << (s.plan_for_hold ? planned_for_hold_order() + "; " + planned_for_hold_checks()
                        : std::string("options by free grasps (the paper's)"))
    << ", physics " << bin_picking::pick_spec_json(s.pick).dump() << "\n";
  return h.str();
}

}  // namespace

namespace {
// the predictors of a pick: q, r and Q, λ straight down, the database's further measures, and for comparison how near
// the pinching line passes the centre of mass (gravity's lever about it, which neither q nor r models), negated so
// that higher predicts success
struct Predictors {
  std::vector<double> q, r, Q, lambda, near;
  std::vector<std::pair<std::string, std::vector<double>>> scores;
};

Predictors predictors_of(const geom::Part& part, const io::GraspSelection& predict) {
  Predictors p;
  for (const auto& g : predict.grasps) {
    p.q.push_back(g.q), p.r.push_back(g.r), p.Q.push_back(g.Q), p.lambda.push_back(g.lambda);
    const Eigen::Vector3d x = g.pose.linear().col(0), c = part.report.centre_of_mass - g.pose.translation();
    p.near.push_back(-(c - c.dot(x) * x).norm());
  }
  p.scores = {{"q", p.q}, {"r", p.r}, {"Q", p.Q}, {"lambda_down", p.lambda}};
  // the database's further measures, when every grasp of the prediction set has them (p_hold: generate --draws)
  if (!predict.grasps.empty())
    for (std::size_t k = 0; k < predict.grasps[0].measures.size(); ++k) {
      std::vector<double> v;
      for (const auto& g : predict.grasps)
        if (k < g.measures.size() && g.measures[k].first == predict.grasps[0].measures[k].first) v.push_back(g.measures[k].second);
      if (v.size() == predict.grasps.size()) p.scores.emplace_back(predict.grasps[0].measures[k].first, std::move(v));
    }
  p.scores.emplace_back("-lever", p.near);
  return p;
}

// the experiment's results with what the reports print of them
struct Report {
  const PickExperimentArgs& a;
  bin_picking::PickExperimentResult r;
  bin_picking::PickExperimentSummary s;
  bin_picking::PairedTTest options;
  std::size_t picks = 0;
  double secs = 0.0;
  std::string head, other_engine;
};

void write_piles_csv(const Report& rep) {
  const auto& r = rep.r;
  const auto& a = rep.a;
  const auto& head = rep.head;
  std::ostringstream c;
  c << head << "pile,seed,options_generated,options_nominal,best_generated,outcome_generated,best_nominal,outcome_nominal,"
               "option_picks,option_successes";
  for (auto name : bin_picking::kCheckNames) c << ',' << name << "_removed," << name << "_removed_held," << name << "_best";
  c << ",cleared_generated,cleared_nominal,clear_picks_generated,clear_picks_nominal\n";
  for (std::size_t i = 0; i < r.piles.size(); ++i) {
    const auto& p = r.piles[i];
    c << i << ',' << p.seed << ',' << p.options_generated << ',' << p.options_nominal << ',' << p.best_generated << ','
      << (p.best_generated >= 0 ? bin_picking::name(p.outcome_generated) : "") << ',' << p.best_nominal << ','
      << (p.best_nominal >= 0 ? bin_picking::name(p.outcome_nominal) : "") << ',' << p.option_picks << ',' << p.option_successes;
    for (const auto& e : p.checks) c << ',' << e.removed << ',' << e.removed_succeeded << ',' << e.best;
    if (p.cleared)
      c << ',' << p.clear_generated.cleared << ',' << p.clear_nominal.cleared << ',' << p.clear_generated.attempts.size() << ','
        << p.clear_nominal.attempts.size() << '\n';
    else
      c << ",,,,\n";
  }
  core::write_file_atomically(a.csv, c.str());
}

void write_trials_csv(const Report& rep, const Predictors& pr) {
  const auto& r = rep.r;
  const auto& a = rep.a;
  const auto& head = rep.head;
  const auto& q = pr.q;
  const auto& rr = pr.r;
  const auto& Q = pr.Q;
  const auto& lambda = pr.lambda;
  const auto& near = pr.near;
  std::ostringstream c;
  c << head << "pile,part,grasp,q,r,Q,lambda_down,lambda_pile,lever_mm,outcome,outcome_other_engine,turned\n";
  for (const auto& t : r.trials)
    c << t.pile << ',' << t.part << ',' << t.grasp << ',' << q[t.grasp] << ',' << rr[t.grasp] << ',' << Q[t.grasp] << ','
      << lambda[t.grasp] << ',' << t.lambda << ',' << -near[t.grasp] << ',' << bin_picking::name(t.outcome) << ','
      << (t.other >= 0 ? bin_picking::name(static_cast<bin_picking::PickOutcome>(t.other)) : "") << ',' << t.turned << '\n';
  core::write_file_atomically(a.trials_csv, c.str());
}

void print_json(const Report& rep) {
  const auto& [a, r, s, options, picks, secs, head, other_engine] = rep;
  nlohmann::json outcomes, checks = nlohmann::json::object();
  for (std::size_t k = 0; k < s.trial_outcomes.size(); ++k) outcomes[std::string(bin_picking::kPickOutcomeNames[k])] = s.trial_outcomes[k];
  for (std::size_t c = 0; c < s.checks.size(); ++c) {
    const auto& k = s.checks[c];
    checks[std::string(bin_picking::kCheckNames[c])] = {
        {"setting", a.spec.checks[c]}, {"options_removed", k.removed}, {"removed_held", k.removed_succeeded},
        {"options_kept", k.kept}, {"kept_held", k.kept_succeeded}, {"best_option_success", estimate_json(k.best)}};
  }
  nlohmann::json auc, rho, auc_other, rho_other;
  for (const auto& p : s.predictors) auc[p.name] = estimate_json(p.auc), rho[p.name] = estimate_json(p.rho);
  for (const auto& p : s.predictors_other) auc_other[p.name] = estimate_json(p.auc), rho_other[p.name] = estimate_json(p.rho);
  std::cout << nlohmann::json{
        {"piles", r.piles.size()}, {"picks", picks}, {"seconds", secs},
        {"options", {{"generated_mean", options.mean_a}, {"nominal_mean", options.mean_b}, {"p_two_sided", options.p_two_sided}}},
        {"best_option_success", {{"generated", estimate_json(s.success_generated)}, {"nominal", estimate_json(s.success_nominal)},
                                 {"generated_only", s.generated_only}, {"nominal_only", s.nominal_only}, {"mcnemar_p", s.mcnemar_p}}},
        {"clearance", {{"piles", s.clearance.df + 1}, {"generated_mean", s.clearance.mean_a}, {"generated_sd", s.clearance.sd_a},
                       {"nominal_mean", s.clearance.mean_b}, {"nominal_sd", s.clearance.sd_b}, {"p_two_sided", s.clearance.p_two_sided}}},
        {"option_success", estimate_json(s.option_success)},
        {"prediction", {{"trials", r.trials.size()}, {"success", estimate_json(s.trial_success)}, {"outcomes", outcomes},
                        {"auc", auc}, {"spearman", rho}}},
        {"checks", checks},
        {"engines", {{"primary", bin_picking::name(a.spec.pick.engine)}, {"other", s.both_picked ? other_engine : ""},
                     {"both_picked", s.both_picked}, {"agree", s.engines_agree}, {"cohen_kappa", s.kappa},
                     {"auc_other", auc_other}, {"spearman_other", rho_other}}}}.dump(2) << "\n";
}

void print_text(const Report& rep) {
  const auto& [a, r, s, options, picks, secs, head, other_engine] = rep;
  std::printf("picks       %zu piles x %d parts, %zu picks in %.1f s\n", r.piles.size(), a.spec.piles.pile.count, picks, secs);
  std::printf("%-44s %-26s %-26s\n", "", "{G}", "{N}");
  std::printf("%-44s %-26.2f %-26.2f  paired t p = %.3g\n", "valid picking options per pile (mean)", options.mean_a, options.mean_b,
              options.p_two_sided);
  std::printf("%-44s %-26s %-26s  McNemar p = %.3g (%d vs %d piles)\n", "best option's pick held [95 % CI]",
              shown(s.success_generated, true).c_str(), shown(s.success_nominal, true).c_str(), s.mcnemar_p, s.generated_only,
              s.nominal_only);
  std::printf("%-44s %-26s %-26s\n", "piles with an option",
              (std::to_string(s.success_generated.n) + " of " + std::to_string(r.piles.size())).c_str(),
              (std::to_string(s.success_nominal.n) + " of " + std::to_string(r.piles.size())).c_str());
  if (s.clearance.df > 0) {
    char g[48], n[48];
    std::snprintf(g, sizeof g, "%.1f ± %.1f %%", 100 * s.clearance.mean_a, 100 * s.clearance.sd_a);
    std::snprintf(n, sizeof n, "%.1f ± %.1f %%", 100 * s.clearance.mean_b, 100 * s.clearance.sd_b);
    std::printf("%-44s %-26s %-26s  paired t p = %.3g\n", ("bin cleared (" + std::to_string(s.clearance.df + 1) + " piles)").c_str(), g, n,
                s.clearance.p_two_sided);
  }
  std::printf("every {G} option's best grasp held            %s\n", shown(s.option_success, true).c_str());
  std::printf("prediction set: %zu picks, held %s\n", r.trials.size(), shown(s.trial_success, true).c_str());
  std::printf("  %-6s %-28s %-28s\n", "", "ROC AUC [95 % CI]", "Spearman rho [95 % CI]");
  for (const auto& p : s.predictors)
    std::printf("  %-6s %-28s %-28s\n", p.name.c_str(), shown(p.auc, false).c_str(), shown(p.rho, false).c_str());
  std::printf("  (-lever: minus the distance from the centre of mass to the pinching line, mm; not a Pinch score)\n");
  if (s.both_picked) {
    std::printf("the same %d picks in %s: the engines agree on %d (%.1f %%), Cohen's kappa %.3f; on its labels:\n", s.both_picked,
                other_engine.c_str(), s.engines_agree, 100.0 * s.engines_agree / s.both_picked, s.kappa);
    for (const auto& p : s.predictors_other)
      std::printf("  %-6s %-28s %-28s\n", p.name.c_str(), shown(p.auc, false).c_str(), shown(p.rho, false).c_str());
  }
  std::printf("  outcomes:");
  for (std::size_t k = 0; k < s.trial_outcomes.size(); ++k)
    if (s.trial_outcomes[k]) std::printf(" %s %d", std::string(bin_picking::kPickOutcomeNames[k]).c_str(), s.trial_outcomes[k]);
  std::printf("\n%-16s %-9s %-18s %-18s %-24s\n", "check", "setting", "options removed", "removed held", "best option held");
  for (std::size_t c = 0; c < s.checks.size(); ++c) {
    const auto& k = s.checks[c];
    char removed[48], held[48];
    std::snprintf(removed, sizeof removed, "%d of %d", k.removed, k.removed + k.kept);
    std::snprintf(held, sizeof held, "%d (kept: %d of %d)", k.removed_succeeded, k.kept_succeeded, k.kept);
    std::printf("%-16s %-9g %-18s %-18s %-24s\n", std::string(bin_picking::kCheckNames[c]).c_str(), a.spec.checks[c], removed, held,
                shown(k.best, true).c_str());
  }
}
}  // namespace

void run_pick_experiment_verb(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                              const io::GraspSelection& set, const std::vector<io::NominalGraspEntry>& nominal,
                              const io::GraspSelection& predict, const PickExperimentArgs& a) {
  Progress bar("picks", "piles", !a.json);
  const auto t0 = std::chrono::steady_clock::now();
  Report rep{a, bin_picking::run_pick_experiment(part, skeleton, gripper, poses_of(set), poses_of(nominal),
                                                 a.predict_path == a.grasps_path ? std::vector<Eigen::Isometry3d>{} : poses_of(predict),
                                                 a.spec, [&bar](std::size_t d, std::size_t t) { bar.update(d, t); }),
             {}, {}, 0, 0.0, {}, {}};
  rep.secs = seconds_since(t0);
  bar.finish();
  const Predictors pr = predictors_of(part, predict);
  rep.s = bin_picking::summarize(rep.r, pr.scores);
  std::vector<double> og, on;
  for (const auto& p : rep.r.piles) {
    og.push_back(p.options_generated), on.push_back(p.options_nominal);
    rep.picks += p.picks;
  }
  rep.options = bin_picking::paired_t_test(og, on);
  rep.head = header(part, a, set.grasps.size(), nominal.size(), predict.grasps.size());
  rep.other_engine = bin_picking::name(a.spec.pick.engine == bin_picking::PickEngine::kBullet ? bin_picking::PickEngine::kMujoco
                                                                                               : bin_picking::PickEngine::kBullet);
  if (!a.csv.empty()) write_piles_csv(rep);
  if (!a.trials_csv.empty()) write_trials_csv(rep, pr);
  if (a.json)
    print_json(rep);
  else
    print_text(rep);
}

}  // namespace pinch::cli
