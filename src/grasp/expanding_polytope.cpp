// Production ε: an expanding polytope in 6-D wrench space (Zheng 2013's idea, EPA-style), never the whole hull.
//
// An inner polytope P with vertices among the wrenches grows by one support point at a time: take P's facet
// nearest the origin, with outward unit normal u and offset d; if no wrench lies beyond it (h(u) = max_i u·w_i <= d),
// then ε = d exactly: P lies inside the whole hull, so ε >= (distance from the origin to P's boundary) >= d, and
// h(u) = d is a supporting hyperplane of the whole hull, so ε = min_u h(u) <= d. Otherwise the support point w_j
// beyond that facet joins P by beneath-beyond (visible facets replaced by a cone to the horizon). P stays small
// (tens of vertices), so each step costs a few hundred 6-D dot products and small QR solves, not a hull.
//
// Degenerate steps (a new facet whose normal is not determined, the interior point on a facet) give up; the set is
// tried again moved into general position, and only then handed to the qhull reference, which merges facets
// properly; the tests count how rarely that happens.
#include <algorithm>
#include <array>
#include <atomic>
#include <optional>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>

#include "epsilon_common.h"
#include "pinch/grasp/quality.h"

namespace pinch::grasp {

namespace {
constexpr int kDim = 6;
// the relative move that puts a degenerate wrench set in general position (below the methods' agreement)
constexpr double kGeneralPosition = 1e-10;

struct SimplexFacet {
  std::array<int, kDim> v;   // wrench indices
  std::array<int, kDim> nb;  // nb[k]: the facet across the ridge opposite v[k]
  Wrench n;                  // outward unit normal
  double d = 0.0;            // n·x = d on the facet
  bool alive = true;
};

class ExpandingPolytope {
 public:
  ExpandingPolytope(const std::vector<Wrench>& w, double scale) : w_(w), tol_(kBoundaryTolerance * scale), scale_(scale) {}

  // Grows P from a full-dimensional starting simplex; returns ε, or nullopt when a degenerate step needs qhull.
  std::optional<Quality> run() {
    std::array<int, kDim + 1> s;
    if (!start_simplex(s)) return Quality{0.0, QualityReason::kFlatHull};
    interior_ = Wrench::Zero();
    for (int i : s) interior_ += w_[i] / double(kDim + 1);
    for (int k = 0; k <= kDim; ++k) {
      SimplexFacet f;
      int p = 0;
      for (int j = 0; j <= kDim; ++j)
        if (j != k) f.v[p] = s[j], f.nb[p] = j, ++p;  // facet j omits s[j]: it is across the ridge opposite s[j]
      if (!plane(f)) return std::nullopt;
      queue_.emplace(f.d, static_cast<int>(facets_.size()));
      facets_.push_back(f);
    }
    in_p_.assign(w_.size(), false);
    for (int i : s) in_p_[i] = true;
    for (std::size_t step = 0; step <= w_.size(); ++step) {
      while (!facets_[queue_.top().second].alive) queue_.pop();  // replaced facets leave lazily
      const int nearest = queue_.top().second;
      const SimplexFacet& f = facets_[nearest];
      std::size_t j = 0;
      double h = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < w_.size(); ++i)
        if (const double v = f.n.dot(w_[i]); v > h) h = v, j = i;
      if (h <= f.d + tol_) return classify_epsilon(f.d, scale_);
      if (in_p_[j]) return std::nullopt;  // a vertex of P beyond one of its facets: P is no longer convex enough
      if (!add(static_cast<int>(j), nearest)) return std::nullopt;
    }
    return std::nullopt;
  }

 private:
  // The first point farthest from the centroid, then each next one farthest from the affine hull of those chosen:
  // a well-shaped simplex. False when the wrenches span fewer than 6 dimensions.
  bool start_simplex(std::array<int, kDim + 1>& s) const {
    Wrench centroid = Wrench::Zero();
    for (const auto& x : w_) centroid += x / double(w_.size());
    std::size_t first = 0;
    for (std::size_t i = 1; i < w_.size(); ++i)
      if ((w_[i] - centroid).squaredNorm() > (w_[first] - centroid).squaredNorm()) first = i;
    s[0] = static_cast<int>(first);
    std::array<Wrench, kDim> basis;  // orthonormal directions of the chosen simplex
    for (int k = 1; k <= kDim; ++k) {
      double best = -1.0;
      std::size_t at = 0;
      Wrench at_r = Wrench::Zero();
      for (std::size_t i = 0; i < w_.size(); ++i) {
        Wrench r = w_[i] - w_[s[0]];
        for (int b = 0; b < k - 1; ++b) r -= basis[b].dot(r) * basis[b];
        if (const double len = r.norm(); len > best) best = len, at = i, at_r = r;
      }
      if (best <= 1e-9 * scale_) return false;
      s[k] = static_cast<int>(at);
      basis[k - 1] = at_r / best;
    }
    return true;
  }

  // Hyperplane through the facet's six vertices, oriented away from the interior point. False when degenerate.
  // Modified Gram-Schmidt on the five edges, then the outward direction (vertex minus interior point) with those
  // five directions projected out: a tenth of a Householder QR's work, as exact for these well-scaled edges.
  bool plane(SimplexFacet& f) const {
    std::array<Wrench, kDim - 1> b;
    const double degenerate = 1e-12 * scale_;
    for (int k = 0; k < kDim - 1; ++k) {
      b[k] = w_[f.v[k + 1]] - w_[f.v[0]];
      for (int pass = 0; pass < 2; ++pass)  // twice is enough (Kahan): the edges can be nearly parallel
        for (int j = 0; j < k; ++j) b[k] -= b[j].dot(b[k]) * b[j];
      const double len = b[k].norm();
      if (len <= degenerate) return false;  // the five edges are (nearly) dependent
      b[k] /= len;
    }
    Wrench n = w_[f.v[0]] - interior_;
    for (int pass = 0; pass < 2; ++pass)
      for (int j = 0; j < kDim - 1; ++j) n -= b[j].dot(n) * b[j];
    const double len = n.norm();
    if (len <= degenerate) return false;  // the interior point is on it
    f.n = n / len;
    f.d = f.n.dot(w_[f.v[0]]);
    return true;
  }

  // Beneath-beyond: the facets p sees are replaced by facets joining p to their horizon ridges.
  bool add(int p, int seen_first) {
    const Wrench& x = w_[p];
    std::vector<int> visible{seen_first}, stack{seen_first};
    facets_[seen_first].alive = false;  // "alive = false" marks visible during the search
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g : facets_[f].nb)
        if (facets_[g].alive && facets_[g].n.dot(x) > facets_[g].d + tol_) {
          facets_[g].alive = false;
          visible.push_back(g), stack.push_back(g);
        }
    }
    // one new facet per horizon ridge: the visible facet with p in place of the vertex across that ridge
    // a ridge through p is named by its four other vertices, 16 bits each (run() refuses larger sets)
    using Edge = Ridge;
    std::vector<Edge>& open = open_;
    open.clear();
    const int first_new = static_cast<int>(facets_.size());
    for (int f : visible)
      for (int k = 0; k < kDim; ++k) {
        const int g = facets_[f].nb[k];
        if (!facets_[g].alive) continue;
        SimplexFacet nf;
        nf.v = facets_[f].v;
        nf.v[k] = p;
        nf.nb.fill(-1);
        nf.nb[k] = g;
        if (!plane(nf)) return false;
        const int id = static_cast<int>(facets_.size());
        for (int& back : facets_[g].nb)
          if (back == f) back = id;
        // the other ridges of the new facet contain p; each is shared with one other new facet
        for (int r = 0; r < kDim; ++r) {
          if (r == k) continue;
          std::array<int, kDim - 2> key;
          int m = 0;
          for (int i = 0; i < kDim; ++i)
            if (i != r && i != k) key[m++] = nf.v[i];
          std::sort(key.begin(), key.end());
          std::uint64_t packed = 0;
          for (int v : key) packed = packed << 16 | static_cast<std::uint64_t>(v);
          open.push_back({packed, id, r});
        }
        queue_.emplace(nf.d, id);
        facets_.push_back(nf);
      }
    if (static_cast<int>(facets_.size()) == first_new) return false;
    std::sort(open.begin(), open.end(), [](const Edge& a, const Edge& b) { return a.key < b.key || (a.key == b.key && a.facet < b.facet); });
    for (std::size_t i = 0; i < open.size(); i += 2) {
      if (i + 1 >= open.size() || open[i].key != open[i + 1].key) return false;  // not a closed surface
      if (i + 2 < open.size() && open[i + 2].key == open[i].key) return false;  // a ridge on more than two facets
      facets_[open[i].facet].nb[open[i].slot] = open[i + 1].facet;
      facets_[open[i + 1].facet].nb[open[i + 1].slot] = open[i].facet;
    }
    in_p_[p] = true;
    return true;
  }

  const std::vector<Wrench>& w_;
  const double tol_, scale_;
  Wrench interior_;
  std::vector<SimplexFacet> facets_;
  std::vector<bool> in_p_;
  // alive facets by distance from the origin, nearest first (ties: the older facet)
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue_;
  struct Ridge { std::uint64_t key; int facet, slot; };
  std::vector<Ridge> open_;
};
}  // namespace

namespace {
std::atomic<std::size_t> calls{0}, fallbacks{0};
}  // namespace

Quality epsilon_support(const std::vector<Wrench>& w) {
  calls.fetch_add(1, std::memory_order_relaxed);
  if (w.size() < kDim + 1) return {0.0, QualityReason::kFlatHull};
  if (w.size() >= (1u << 16)) return epsilon_qhull(w);  // ridge keys hold 16-bit indices
  const double scale = epsilon_scale(w);
  if (const auto q = ExpandingPolytope(w, scale).run()) return *q;
  // a degenerate step: wrenches of contacts on one flat face lie in common hyperplanes, so a new facet's normal is
  // not determined. Moved by kGeneralPosition of their scale, each along its own fixed direction, they are in
  // general position, and ε moves by at most that much (well inside the methods' 1e-9 agreement); only if that
  // fails too does qhull, which merges facets, take the set.
  std::vector<Wrench> moved = w;
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (int k = 0; k < kDim; ++k) {
      std::uint64_t h = (i + 1) * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(k) + 1) * 0xC2B2AE3D27D4EB4Full;
      h ^= h >> 31, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 29;
      moved[i][k] += kGeneralPosition * scale * (static_cast<double>(h >> 11) / 9007199254740992.0 - 0.5);
    }
  if (const auto q = ExpandingPolytope(moved, scale).run()) return *q;
  fallbacks.fetch_add(1, std::memory_order_relaxed);
  return epsilon_qhull(w);
}

EpsilonSupportCounts epsilon_support_counts() { return {calls.load(), fallbacks.load()}; }

}  // namespace pinch::grasp
