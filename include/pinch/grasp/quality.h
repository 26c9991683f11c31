// Stability q: GraspIt!'s epsilon quality, the L1 Ferrari-Canny measure over friction-pyramid wrenches (paper §II-B).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

#include "pinch/core/grasp.h"
#include "pinch/core/params.h"

namespace pinch::grasp {

using Wrench = Eigen::Matrix<double, 6, 1>;

/// Why a grasp's q is what it is. Everything but kStable has q = 0.
enum class QualityReason : std::uint8_t {
  kStable = 0,         ///< origin strictly inside the L1 grasp wrench space, q > 0
  kNotEvaluated = 1,   ///< no contacts on both fingers (status other than contacts)
  kOriginOutside = 2,  ///< the origin is on or outside the hull: not force closure
  kFlatHull = 3,       ///< the wrenches span fewer than 6 dimensions
  kHullError = 4,      ///< qhull failed for another reason (precision, memory)
};
std::string_view to_string(QualityReason r);

/// Conventions of q; written into every database.
struct QualityModel {
  double mu = core::kDefaultMu;    ///< Coulomb friction coefficient
  int cone_edges = core::kDefaultConeEdges;  ///< pyramid edges f_k = n + μ(cos(2πk/m) t1 + sin(2πk/m) t2), not normalised
  double torque_scale = 1.0;       ///< R_max (mm): torques are (c - COM) x f / R_max
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  /// Orients each pyramid about its normal: t1 = this direction made tangent. Scoring passes the gripper's approach
  /// direction a, so q moves with the part and gripper instead of depending on the world axes. Zero: see below.
  Eigen::Vector3d tangent_reference = Eigen::Vector3d::Zero();
};

/// The edge wrenches of all contacts, cone_edges per contact, in contact order. t1 = tangent_reference made
/// orthogonal to n and normalised; when that is zero or parallel to n, t1 = normalise(n x e) with e the world axis
/// least aligned with n. t2 = n x t1.
std::vector<Wrench> contact_wrenches(const core::Contact* contacts, std::size_t count, const QualityModel& model);

struct Quality {
  double q = 0.0;
  QualityReason reason = QualityReason::kNotEvaluated;
};

/// q at or below this fraction of the largest wrench norm means the origin is on the hull's boundary: not stable.
constexpr double kBoundaryTolerance = 1e-12;

/// Reference ε: the full 6-D convex hull by qhull (libqhull_r "Qt", rerun with "Qt Q12", "Qt Q12 Q14" and last
/// "QJ" (joggled with qhull's fixed seed) when qhull stops on a precision error; deterministic); q = the smallest distance from the origin to
/// a facet hyperplane.
Quality epsilon_qhull(const std::vector<Wrench>& wrenches);

/// Production ε, exact without the full hull: an expanding polytope (EPA-style, after Zheng 2013) grows from a
/// starting simplex by the support point beyond its facet nearest the origin, until no wrench lies beyond that facet;
/// its distance is then ε. A degenerate step falls back to epsilon_qhull. Agrees with it to 1e-9 relative (tested).
Quality epsilon_support(const std::vector<Wrench>& wrenches);
/// How many epsilon_support calls in this process fell back to qhull, and how many ran in all (diagnostics).
struct EpsilonSupportCounts { std::size_t calls = 0, fallbacks = 0; };
EpsilonSupportCounts epsilon_support_counts();

}  // namespace pinch::grasp
