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
#include <bit>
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
// how far a facet derived from its neighbours may lie off its own vertices, relative to the wrench scale: the
// rounding of plane()'s Gram-Schmidt, well inside the 1e-14 absolute agreement with qhull the tests hold
constexpr double kRidgePlaneResidual = 1e-15;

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
    facets_.reserve(64 * kDim);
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
      // ε <= h(u) for every unit u: once a support value is at or below the tolerance the verdict is "not force
      // closure" whatever the rest of the hull is, as classify_epsilon would give at the end
      if (h <= tol_) return Quality{0.0, QualityReason::kOriginOutside};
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

  // The new facet through horizon ridge R and point x, from the two facets that meet at R: both normals are
  // orthogonal to R's four edge directions, so (when they differ) they span R's 2-D orthogonal complement, which holds
  // the new normal too; the one combination orthogonal to x - r0 is it. A sixth of plane()'s work. Checked against
  // the facet's own six vertices, and refused (plane() then computes it from scratch) when it is off them by more
  // than plane()'s own rounding, as it is when the two facets are nearly coplanar.
  bool plane_from_ridge(SimplexFacet& nf, int k, const SimplexFacet& seen, const SimplexFacet& unseen) const {
    const Wrench& x = w_[nf.v[k]];
    const Wrench& r0 = w_[nf.v[(k + 1) % kDim]];  // any vertex but x is on the ridge
    const Wrench e = x - r0;
    Wrench n = unseen.n.dot(e) * seen.n - seen.n.dot(e) * unseen.n;
    const double len = n.norm();
    if (!(len > 1e-3 * e.norm())) return false;
    n /= len;
    if (n.dot(r0 - interior_) < 0.0) n = -n;
    const double d = n.dot(x);
    for (int v : nf.v)
      if (std::abs(n.dot(w_[v]) - d) > kRidgePlaneResidual * scale_) return false;
    nf.n = n;
    nf.d = n.dot(w_[nf.v[0]]);
    return true;
  }

  // Beneath-beyond: the facets p sees are replaced by facets joining p to their horizon ridges.
  bool add(int p, int seen_first) {
    const Wrench& x = w_[p];
    std::vector<int>&visible = visible_, &stack = stack_;
    visible.assign(1, seen_first), stack.assign(1, seen_first);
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
    open_.clear();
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
        if (!plane_from_ridge(nf, k, facets_[f], facets_[g]) && !plane(nf)) return false;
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
          for (auto [a, b] : {std::pair{0, 1}, {2, 3}, {0, 2}, {1, 3}, {1, 2}})  // a sorting network, no branches
            if (key[a] > key[b]) std::swap(key[a], key[b]);
          std::uint64_t packed = 0;
          for (int v : key) packed = packed << 16 | static_cast<std::uint64_t>(v);
          open_.push_back({packed, id, r, false});
        }
        queue_.emplace(nf.d, id);
        facets_.push_back(nf);
      }
    if (static_cast<int>(facets_.size()) == first_new || !link_ridges()) return false;
    in_p_[p] = true;
    return true;
  }

  // Joins the new facets across their ridges through p, each of which must lie on exactly two of them: an
  // open-addressed table keyed by the ridge's other four vertices, linear in the new facets (a sort was not).
  bool link_ridges() {
    std::size_t size = 16;
    while (size < 2 * open_.size()) size *= 2;
    table_.assign(size, -1);
    const int shift = 64 - std::countr_zero(size);
    for (std::size_t i = 0; i < open_.size(); ++i) {
      for (std::size_t h = (open_[i].key * 0x9E3779B97F4A7C15ull) >> shift;; h = (h + 1) & (size - 1)) {
        if (table_[h] < 0) { table_[h] = static_cast<int>(i); break; }
        Ridge& first = open_[table_[h]];
        if (first.key != open_[i].key) continue;
        if (first.paired) return false;  // a ridge on more than two facets
        facets_[first.facet].nb[first.slot] = open_[i].facet;
        facets_[open_[i].facet].nb[open_[i].slot] = first.facet;
        first.paired = open_[i].paired = true;
        break;
      }
    }
    for (const Ridge& r : open_)
      if (!r.paired) return false;  // not a closed surface
    return true;
  }

  const std::vector<Wrench>& w_;
  const double tol_, scale_;
  Wrench interior_;
  std::vector<SimplexFacet> facets_;
  std::vector<bool> in_p_;
  // alive facets by distance from the origin, nearest first (ties: the older facet)
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue_;
  struct Ridge { std::uint64_t key; int facet, slot; bool paired; };
  std::vector<Ridge> open_;
  std::vector<int> table_, visible_, stack_;
};
}  // namespace

namespace {
std::atomic<std::size_t> calls{0}, fallbacks{0};
// each wrench moved by up to move along its own fixed pseudo-random direction: the same bytes on every run
std::vector<Wrench> moved_into_general_position(const std::vector<Wrench>& w, double move) {
  std::vector<Wrench> moved = w;
  for (std::size_t i = 0; i < moved.size(); ++i)
    for (int k = 0; k < kDim; ++k) {
      std::uint64_t h = (i + 1) * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(k) + 1) * 0xC2B2AE3D27D4EB4Full;
      h ^= h >> 31, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 29;
      moved[i][k] += move * (static_cast<double>(h >> 11) / 9007199254740992.0 - 0.5);
    }
  return moved;
}
}  // namespace

Quality epsilon_support(const std::vector<Wrench>& w) {
  calls.fetch_add(1, std::memory_order_relaxed);
  if (w.size() < kDim + 1) return {0.0, QualityReason::kFlatHull};
  if (w.size() >= (1u << 16)) return epsilon_qhull(w);  // ridge keys hold 16-bit indices
  const double scale = epsilon_scale(w);
  if (const auto q = ExpandingPolytope(w, scale).run()) return *q;
  // a degenerate step: wrenches of contacts on one flat face lie in common hyperplanes, so a new facet's normal is
  // not determined. Moved by kGeneralPosition of their scale, each along its own fixed direction, they are in
  // general position, and ε moves by at most that much (well inside the methods' 1e-9 agreement). A set that is
  // still degenerate (many contacts on a finely faceted cylinder) is moved ten and a hundred times as far before
  // qhull, which merges facets but takes a second on such a set, gets it.
  for (const double move : {kGeneralPosition, 10.0 * kGeneralPosition, 100.0 * kGeneralPosition})
    if (const auto q = ExpandingPolytope(moved_into_general_position(w, move * scale), scale).run()) return *q;
  fallbacks.fetch_add(1, std::memory_order_relaxed);
  return epsilon_qhull(w);
}

EpsilonSupportCounts epsilon_support_counts() { return {calls.load(), fallbacks.load()}; }

}  // namespace pinch::grasp
