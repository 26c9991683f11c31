// The built-in rows of the measure registry and its lookups (measures.h).
#include "pinch/grasp/measures.h"

namespace pinch::grasp {

namespace {
std::vector<Measure>& registry() {
  static std::vector<Measure> r{
      {"q", "", "contacts, μ, cone edges, centre of mass, R_max",
       "not force closure, a flat wrench set, no contacts on both fingers",
       "stability: GraspIt!'s epsilon, the L1 Ferrari-Canny measure (paper §II-B)", nullptr},
      {"r", "", "q over the neighbourhood ρ", "not robust: a neighbour in ρ missing, infeasible or unstable",
       "robustness: 1 / σ of q over the 3 × 3 × 3 neighbourhood (paper §II-B)", nullptr},
      {"Q", "", "q and r over the robust set", "not robust", "overall quality Q = q̂^α·r̂ (paper §II-B)", nullptr},
      {"lambda", "", "contacts, pose, mass (density × volume), centre of mass, F, μ, pad radius, gravity, lift",
       "no contacts on both fingers",
       "load resistance: the largest multiple of the part's weight under lift the grasp holds, gravity along the "
       "approach (load_resistance.h); >= 1 holds",
       nullptr},
      {"p_hold", "", "the mesh, the gripper, lambda's inputs and the σ's; draws > 0",
       "not robust (not drawn), or no draw held",
       "Monte-Carlo probability that lambda >= 1 when pose, μ, mass and centre of mass are perturbed "
       "(hold_probability.h)",
       nullptr},
      {"lambda_patch", "", "the mesh, the gripper and lambda's inputs",
       "not robust (not computed), or no contacts on both fingers",
       "load resistance with each pad's torsion and tilt limits from its contact patch instead of the pad-sized disc, "
       "gravity along the approach (contact_patch.h); >= 1 holds",
       nullptr},
  };
  return r;
}
}  // namespace

const std::vector<Measure>& measures() { return registry(); }

bool register_measure(Measure m) {
  if (find_measure(m.name) || m.name.empty() || !m.compute) return false;
  registry().push_back(std::move(m));
  return true;
}

const Measure* find_measure(const std::string& name) {
  for (const Measure& m : registry())
    if (m.name == name) return &m;
  return nullptr;
}

std::string measure_names() {
  std::string s;
  for (const Measure& m : registry()) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

}  // namespace pinch::grasp
