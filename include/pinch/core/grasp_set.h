// Everything one generation run produced and everything that made it: the grasp database held in memory.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pinch/core/grasp.h"
#include "pinch/core/params.h"

namespace pinch::core {

/// Loop counts and steps of the (segment, d, θ, φ) grid; samples are stored in this order, all of them.
struct GridShape {
  double delta_d = 0.0, delta_theta = 0.0, delta_phi = 0.0;
  double average_radius = 0.0;     ///< R used for Δθ = Δφ = Δd / R (mm)
  int n_theta = 0, n_phi = 0;
  std::vector<int> n_d;            ///< per segment
  std::vector<std::size_t> first;  ///< flat index of each segment's first sample
  std::size_t total = 0;           ///< Σ n_d[i]·n_θ·n_φ
  std::size_t paper_total = 0;     ///< the same at the paper's Δθ = Δφ = Δd / R, before any sample budget

  std::size_t flat(const GridIndex& g) const {
    return first[g.segment] + (static_cast<std::size_t>(g.i_d) * n_theta + g.i_theta) * n_phi + g.i_phi;
  }
  GridIndex index(std::size_t flat) const;
  std::size_t positions() const;  ///< Σ n_d[i]
};

/// Stability, robustness and overall quality of every sample (paper §II-B); empty until scored.
struct GraspScores {
  static constexpr std::uint8_t kStable = 1;     ///< q > 0
  static constexpr std::uint8_t kRobust = 2;     ///< every neighbour in ρ exists, is feasible and stable
  static constexpr std::uint8_t kSigmaZero = 4;  ///< σ of q over ρ was 0; r set to the largest finite r (see robustness.h)
  std::vector<double> q, r, Q;          ///< per sample; r and Q are 0 unless robust
  std::vector<std::uint8_t> reason;     ///< grasp::QualityReason per sample
  std::vector<std::uint8_t> flags;      ///< bit set of the constants above
  /// λ (grasp/load_resistance.h) of every sample with contacts for a straight-down pick, 0 elsewhere, and which limit
  /// binds (grasp::BindingLimit)
  std::vector<double> lambda;
  std::vector<std::uint8_t> binding;
  // the load λ was computed for (score_grasps copies them from the Params and the set)
  double density = Params{}.density, grip_force = Params{}.grip_force, lift_acceleration = Params{}.lift_acceleration;
  double pad_radius = 0.0, mass = 0.0;  ///< mm, kg
  /// Further measures of the registry (grasp/measures.h), one value per sample, by name: p_hold when Monte Carlo ran,
  /// and any registered measure. In the registry's order.
  std::vector<std::pair<std::string, std::vector<double>>> columns;
  // the model q and Q were computed with (score_grasps copies them from the Params); defaults are the Params'
  double mu = Params{}.mu, torque_scale = 1.0, alpha = Params{}.alpha;
  int cone_edges = Params{}.cone_edges;
  std::array<int, 3> rho = Params{}.rho;
  QualityMethod method = Params{}.quality_method;
  bool present() const { return !q.empty(); }
  /// The values of a measure by name (q, r, Q, lambda or a column), or null when the set has none of it.
  const std::vector<double>* values(std::string_view name) const;
  std::size_t count(std::uint8_t flag) const;
};

struct GraspSet {
  // provenance: enough to reproduce the run and to check it against other tools
  std::string part_file, part_sha256, part_units;
  std::string skeleton_json, gripper_json, params_json;  ///< the inputs exactly as used (R and Δθ, Δφ resolved)
  std::string repair_json;  ///< what repair on import did to the part (geom::RepairReport::to_json)
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< part frame, mm
  double max_radius = 0.0;                                     ///< mm, torque scale of q
  double volume = 0.0;      ///< mm³ of the solid: the mass of the load (λ) is density times this
  double pad_radius = 0.0;  ///< mm: the pads' contact disc a, resolved (params.pad_radius or the gripper's pads)
  std::string generator = "pinch";

  GridShape grid;
  std::vector<GraspSample> samples;  ///< grid order: segment, i_d, i_θ, i_φ
  std::vector<Contact> contacts;     ///< referenced by each sample's contact range
  GraspScores scores;

  std::size_t count(GraspStatus s) const;
  std::size_t feasible() const;
};

/// Robust samples ranked by Q (best first; ties by grid order), then the first floor(percent/100 · robust) of them
/// (at least one when any is robust): the set {G} of `pinch select --top P%` and the studio's "top" filter.
/// Returns flat sample indices. Needs a scored set.
std::vector<std::size_t> top_by_quality(const GraspSet& set, double percent);
/// The same, a fixed count instead of a share.
std::vector<std::size_t> top_count_by_quality(const GraspSet& set, std::size_t count);

/// The same ranking by any measure the set has (GraspScores::values; higher is better), over the robust samples;
/// throws InputError("", "--by", ...) when it has no such measure.
std::vector<std::size_t> top_by_measure(const GraspSet& set, std::string_view measure, double percent);
std::vector<std::size_t> top_count_by_measure(const GraspSet& set, std::string_view measure, std::size_t count);

/// The conventions written into every database and export, in words.
extern const char* const kGraspConventions;

}  // namespace pinch::core
