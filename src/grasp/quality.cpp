// Friction-pyramid wrenches and the qhull reference for the epsilon quality (the production ε: expanding_polytope.cpp).
#include "pinch/grasp/quality.h"

#include "epsilon_common.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

namespace pinch::grasp {

std::string_view to_string(QualityReason r) {
  switch (r) {
    case QualityReason::kStable: return "stable";
    case QualityReason::kNotEvaluated: return "not_evaluated";
    case QualityReason::kOriginOutside: return "origin_outside";
    case QualityReason::kFlatHull: return "flat_hull";
    case QualityReason::kHullError: return "hull_error";
  }
  return "unknown";
}

std::vector<Wrench> contact_wrenches(const core::Contact* contacts, std::size_t count, const QualityModel& m) {
  std::vector<Wrench> out;
  out.reserve(count * m.cone_edges);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d n = contacts[i].normal;
    Eigen::Vector3d t1 = m.tangent_reference - m.tangent_reference.dot(n) * n;
    if (t1.norm() > 1e-6 * std::max(1.0, m.tangent_reference.norm())) {
      t1.normalize();
    } else {
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(n[k]) < std::abs(n[axis])) axis = k;
      t1 = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
    }
    const Eigen::Vector3d t2 = n.cross(t1);
    const Eigen::Vector3d r = (contacts[i].point - m.centre_of_mass) / m.torque_scale;
    for (int k = 0; k < m.cone_edges; ++k) {
      const double a = 2.0 * M_PI * k / m.cone_edges;
      const Eigen::Vector3d f = n + m.mu * (std::cos(a) * t1 + std::sin(a) * t2);
      Wrench w;
      w << f, r.cross(f);
      out.push_back(w);
    }
  }
  return out;
}

namespace {
// one qhull run over the wrenches; returns qhull's exit code and, on success, the smallest facet offset
int run_qhull(const std::vector<Wrench>& w, const char* opts, double* min_distance) {
  std::vector<coordT> points(w.size() * 6);
  for (std::size_t i = 0; i < w.size(); ++i)
    for (int k = 0; k < 6; ++k) points[i * 6 + k] = w[i][k];
  static thread_local FILE* sink = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, sink);
  char options[32];
  std::snprintf(options, sizeof options, "%s", opts);
  const int code = qh_new_qhull(qh, 6, static_cast<int>(w.size()), points.data(), False, options, nullptr, sink);
  if (code == qh_ERRnone) {
    *min_distance = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets *min_distance = std::min(*min_distance, -facet->offset);
  }
  int curlong = 0, totlong = 0;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &curlong, &totlong);
  return code;
}

// qhull's default merging, then with wide merges allowed (Q12), then also merging pinched vertices (Q14), and last
// joggled input (QJ, qhull's fixed default seed, so still deterministic): each later one succeeds where the one
// before stops on a precision error, which our nearly coplanar wrench sets provoke
int robust_qhull(const std::vector<Wrench>& w, double* q) {
  int code = qh_ERRnone;
  for (const char* options : {"qhull Qt", "qhull Qt Q12", "qhull Qt Q12 Q14", "qhull QJ"}) {
    code = run_qhull(w, options, q);
    if (code == qh_ERRnone || code == qh_ERRsingular) break;
  }
  return code;
}

}  // namespace

Quality epsilon_qhull(const std::vector<Wrench>& wrenches) {
  if (wrenches.size() < 7) return {0.0, QualityReason::kFlatHull};
  double q = 0.0;
  const int code = robust_qhull(wrenches, &q);
  if (code == qh_ERRsingular) return {0.0, QualityReason::kFlatHull};
  if (code != qh_ERRnone) return {0.0, QualityReason::kHullError};
  return classify_epsilon(q, epsilon_scale(wrenches));
}

}  // namespace pinch::grasp
