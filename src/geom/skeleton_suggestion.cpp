// Suggested skeletons: CGAL mean-curvature-flow skeletonization, then spur pruning and Douglas-Peucker straightening.
// One of the few translation units that include CGAL (MCF and edge collapse are heavy templates: keep them here).
#define CGAL_EIGEN3_ENABLED 1
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "pinch/core/error.h"
#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/ray_chord.h"
#include "pinch/geom/skeleton_refine.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/geom/weld.h"
#include "surface_mesh.h"

namespace pinch::geom {

namespace {
using cgal::K;
using cgal::SurfaceMesh;
using Mcf = CGAL::Mean_curvature_flow_skeletonization<SurfaceMesh>;

Eigen::Vector3d to_eigen(const K::Point_3& p) { return {p.x(), p.y(), p.z()}; }

double solid_area(const core::Mesh& m) {
  double a = 0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) a += core::face_area(m, t);
  return a;
}

// A terminal branch shorter than this many local radii at its junction is a corner spur, not a limb.
constexpr double kSpurRadii = 2.0;
// The flow's work budget: contractions at most (each one linear solve over the remeshed surface)
constexpr int kMcfMaxIterations = 100;
// Past this many triangles (a scan's million) the remeshing's collapse down to SuggestOptions::triangles costs
// tens of seconds: such a surface is first clustered to a quarter of the remeshed edge length and alpha-wrapped at
// that length, which gives the remeshing about the triangles it keeps (the flow's curve moves by the cluster size
// at most, far less than the segments' tolerance)
constexpr std::size_t kMostRemeshedTriangles = 200'000;
constexpr double kClusterShare = 0.25;

// The curve skeleton as plain arrays: points, the local radius at each, and adjacency.
struct Curve {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radius;
  std::vector<std::vector<int>> adjacent;
};

// A maximal run of degree-2 vertices between two junctions (vertices of degree != 2); front == back for a loop.
struct Chain {
  std::vector<int> v;
  bool alive = true;
};

double chain_length(const Curve& c, const Chain& ch) {
  double l = 0;
  for (std::size_t k = 1; k < ch.v.size(); ++k) l += (c.points[ch.v[k]] - c.points[ch.v[k - 1]]).norm();
  return l;
}

std::vector<Chain> trace_chains(const Curve& c) {
  const int n = static_cast<int>(c.points.size());
  std::vector<Chain> chains;
  std::set<std::pair<int, int>> used;
  auto walk = [&](int start, int next) {
    Chain ch{{start}};
    int prev = start, at = next;
    used.insert(std::minmax(prev, at));
    ch.v.push_back(at);
    while (c.adjacent[at].size() == 2 && at != start) {
      const int nx = c.adjacent[at][0] == prev ? c.adjacent[at][1] : c.adjacent[at][0];
      if (used.count(std::minmax(at, nx))) break;
      used.insert(std::minmax(at, nx));
      prev = at, at = nx;
      ch.v.push_back(at);
    }
    chains.push_back(std::move(ch));
  };
  for (int v = 0; v < n; ++v)
    if (c.adjacent[v].size() != 2)
      for (int w : c.adjacent[v])
        if (!used.count(std::minmax(v, w))) walk(v, w);
  for (int v = 0; v < n; ++v)  // what is left are pure loops: start each at its lowest vertex
    for (int w : c.adjacent[v])
      if (!used.count(std::minmax(v, w))) walk(v, w);
  return chains;
}

// Ends of live chains at each vertex (a loop counts twice, as a degree would).
std::map<int, int> end_degrees(const std::vector<Chain>& chains) {
  std::map<int, int> d;
  for (const auto& ch : chains)
    if (ch.alive) ++d[ch.v.front()], ++d[ch.v.back()];
  return d;
}

// Removes short terminal branches and joins the chains that then meet at a vertex of degree 2.
int prune_spurs(const Curve& c, std::vector<Chain>& chains) {
  int pruned = 0;
  for (bool changed = true; changed;) {
    changed = false;
    auto deg = end_degrees(chains);
    for (auto& ch : chains) {
      if (!ch.alive || ch.v.front() == ch.v.back()) continue;
      const int a = ch.v.front(), b = ch.v.back();
      const bool leaf_a = deg[a] == 1, leaf_b = deg[b] == 1;
      if (leaf_a == leaf_b) continue;  // an inner chain, or an isolated one: keep
      const int junction = leaf_a ? b : a;
      if (chain_length(c, ch) < kSpurRadii * c.radius[junction]) {
        ch.alive = false, ++pruned, changed = true;
        --deg[a], --deg[b];
      }
    }
    deg = end_degrees(chains);
    for (auto& [v, d] : deg) {
      if (d != 2) continue;
      std::vector<Chain*> at;
      for (auto& ch : chains)
        if (ch.alive && (ch.v.front() == v || ch.v.back() == v)) at.push_back(&ch);
      if (at.size() != 2) continue;  // a loop through v: leave it
      Chain& x = *at[0];
      Chain& y = *at[1];
      if (x.v.back() != v) std::reverse(x.v.begin(), x.v.end());
      if (y.v.front() != v) std::reverse(y.v.begin(), y.v.end());
      x.v.insert(x.v.end(), y.v.begin() + 1, y.v.end());
      y.alive = false;
      changed = true;
      break;  // degrees changed: recount
    }
  }
  return pruned;
}

double distance_to_line(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Douglas-Peucker on chain positions [i, j]: marks the kept ones.
void straighten(const Curve& c, const Chain& ch, std::size_t i, std::size_t j, double tol, std::vector<bool>& keep) {
  if (j <= i + 1) return;
  double worst = -1;
  std::size_t at = i;
  for (std::size_t k = i + 1; k < j; ++k) {
    const double d = distance_to_line(c.points[ch.v[k]], c.points[ch.v[i]], c.points[ch.v[j]]);
    if (d > worst) worst = d, at = k;
  }
  if (worst <= tol) return;
  keep[at] = true;
  straighten(c, ch, i, at, tol, keep);
  straighten(c, ch, at, j, tol, keep);
}

// MCF's own edge collapse (collapse_short_edges) keeps its queue in a std::set of Polyhedron handles, ordered by
// address: the heap's layout picks which short edge goes first, so two processes gave 10 and 11 nodes on one part.
// This is the same collapse with the queue ordered by halfedge ids numbered in the mesh's list order (what MCF's
// own compute_incident_angle numbers them by), so the same mesh gives the same skeleton in every process. The
// meso-skeleton is reached through the low-level API's const accessor: the object itself is MCF's own, not const.
std::size_t collapse_short_edges_in_order(Mcf& mcf) {
  using Mesh = Mcf::Meso_skeleton;
  using Edge = boost::graph_traits<Mesh>::edge_descriptor;
  Mesh& tm = const_cast<Mesh&>(mcf.meso_skeleton());
  int id = 0;
  for (auto h : halfedges(tm)) h->id() = id++;  // collapse creates no halfedge, so these stay unique
  const double min_sq = mcf.min_edge_length() * mcf.min_edge_length();
  auto key = [&](Edge e) {
    const auto h = halfedge(e, tm);
    return std::min(h->id(), opposite(h, tm)->id());
  };
  auto should_collapse = [&](Edge e) {
    const auto h = halfedge(e, tm);
    const auto vi = source(h, tm), vj = target(h, tm);
    if (vi->is_fixed && vj->is_fixed) return false;
    return CGAL::squared_distance(vi->point(), vj->point()) < min_sq;
  };
  std::map<std::size_t, Edge> queue, blocked;
  for (Edge e : edges(tm))
    if (should_collapse(e)) queue.emplace(key(e), e);
  std::size_t count = 0, before;
  do {
    before = count;
    while (!queue.empty()) {
      const Edge e = queue.begin()->second;
      queue.erase(queue.begin());
      if (!should_collapse(e)) continue;
      if (!CGAL::Euler::does_satisfy_link_condition(e, tm)) {
        blocked.emplace(key(e), e);
        continue;
      }
      const auto h = halfedge(e, tm);
      const auto vi = source(h, tm), vj = target(h, tm);
      const K::Point_3 mid = CGAL::midpoint(vi->point(), vj->point());
      // the edges the collapse removes leave both queues
      for (auto g : {prev(h, tm), prev(opposite(h, tm), tm)}) {
        queue.erase(key(edge(g, tm)));
        blocked.erase(key(edge(g, tm)));
      }
      blocked.erase(key(e));
      // as MCF: the target is kept, at the midpoint, with the removed vertex's input vertices, fixedness and pole
      vj->point() = mid;
      vj->vertices.insert(vj->vertices.end(), vi->vertices.begin(), vi->vertices.end());
      if (vi->is_fixed) vj->is_fixed = true;
      if (CGAL::squared_distance(vi->pole, mid) < CGAL::squared_distance(vj->pole, mid)) vj->pole = vi->pole;
      const auto v = CGAL::Euler::collapse_edge(e, tm);
      for (auto g : CGAL::halfedges_around_target(v, tm))
        if (should_collapse(edge(g, tm))) queue.emplace(key(edge(g, tm)), edge(g, tm));
      ++count;
    }
    if (count == before) break;
    queue.swap(blocked);
  } while (!queue.empty());
  return count;
}

// MCF's contract_until_convergence with the ordered collapse above in place of its own; returns the iterations
// run. MCF's own cap on them (max_iterations) is the work budget that keeps a mesh that never settles from hanging.
int contract_until_convergence(Mcf& mcf, double original_area) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  double last_area = 0;
  for (int iteration = 1;; ++iteration) {
    mcf.contract_geometry();
    collapse_short_edges_in_order(mcf);
    mcf.split_faces();
    mcf.detect_degeneracies();
    const double area = PMP::area(mcf.meso_skeleton());
    if (std::abs(last_area - area) / original_area < mcf.area_variation_factor()) return iteration;
    last_area = area;
    if (iteration >= static_cast<int>(mcf.max_iterations())) return iteration;
  }
}

Curve curve_skeleton(const SurfaceMesh& sm, int& iterations) {
  Mcf::Skeleton skel;
  Mcf mcf(sm);
  mcf.set_max_iterations(kMcfMaxIterations);
  iterations = contract_until_convergence(mcf, CGAL::Polygon_mesh_processing::area(sm));
  mcf.convert_to_skeleton(skel);
  Curve c;
  const auto n = boost::num_vertices(skel);
  c.points.resize(n);
  c.radius.resize(n, 0.0);
  c.adjacent.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    c.points[v] = to_eigen(skel[v].point);
    // the nearest of the surface vertices that contracted onto this point: the local half-thickness
    double nearest = 0;
    for (auto mv : skel[v].vertices) {
      const double d = (to_eigen(sm.point(mv)) - c.points[v]).norm();
      nearest = nearest > 0 ? std::min(nearest, d) : d;
    }
    c.radius[v] = nearest;
  }
  for (auto [e, end] = boost::edges(skel); e != end; ++e) {
    const int a = static_cast<int>(boost::source(*e, skel)), b = static_cast<int>(boost::target(*e, skel));
    if (a == b) continue;
    c.adjacent[a].push_back(b);
    c.adjacent[b].push_back(a);
  }
  for (auto& adj : c.adjacent) std::sort(adj.begin(), adj.end());  // a canonical order, whatever boost's
  // vertices that no mesh vertex collapsed onto take their neighbours' radius
  std::vector<double> known;
  for (double r : c.radius)
    if (r > 0) known.push_back(r);
  const double fallback = known.empty() ? 0.0 : known[known.size() / 2];
  for (auto& r : c.radius)
    if (r <= 0) r = fallback;
  return c;
}

// A scan's surface clustered and wrapped at the remeshing's edge length (kMostRemeshedTriangles)
core::Mesh coarse_wrap(const core::Mesh& surface, double edge, SkeletonSuggestion& out) {
  const double cluster = kClusterShare * edge;
  const core::Mesh clustered = weld(surface, cluster / core::bounds(surface).diagonal()).mesh;
  char line[240];
  std::snprintf(line, sizeof line, "the flow ran on an alpha wrap (alpha %.3g mm) of the part's %zu triangles clustered to %.3g mm, "
                "as more than %zu are too many to remesh", edge, surface.triangles.size(), cluster, kMostRemeshedTriangles);
  out.warnings.emplace_back(line);
  return alpha_wrap(clustered, edge, edge / kWrapOffsetDivisor);
}

// MCF's curve skeleton of a surface remeshing_defect passed, or nullopt (with the reason in `why`) when CGAL
// fails on it after all
std::optional<Curve> mcf_curve(const core::Mesh& given, const SuggestOptions& options, SkeletonSuggestion& out,
                               std::string& why) {
  // MCF wants well-shaped triangles: CAD meshes have long slivers (a shaft is a few dozen of them) and scans have
  // far more triangles than its cost allows. Isotropic remeshing to about options.triangles fixes both.
  const double edge = std::sqrt(solid_area(given) / (0.433 * std::max(100, options.triangles)));
  core::Mesh coarse;
  if (given.triangles.size() > kMostRemeshedTriangles) {
    try {
      coarse = coarse_wrap(given, edge, out);
    } catch (const std::exception& e) {
      why = std::string("CGAL failed on its coarse wrap: ") + e.what();
      return std::nullopt;
    }
    if (why = remeshing_defect(coarse); !why.empty()) return why = "its coarse wrap: " + why, std::nullopt;
  }
  const core::Mesh& surface = coarse.triangles.empty() ? given : coarse;
  SurfaceMesh sm = cgal::to_surface_mesh(surface);
  // CGAL's triangulations and remeshing draw from its default random generator: seed it, so that the same mesh
  // always gives the same skeleton (it is per thread)
  CGAL::get_default_random() = CGAL::Random(0);
  try {
    namespace PMP = CGAL::Polygon_mesh_processing;
    PMP::isotropic_remeshing(faces(sm), edge, sm, CGAL::parameters::number_of_iterations(3));
    sm.collect_garbage();
    out.remeshed_to = static_cast<int>(sm.number_of_faces());
    int iterations = 0;
    Curve c = curve_skeleton(sm, iterations);
    if (iterations >= kMcfMaxIterations)
      out.warnings.push_back("the flow had not settled after its budget of " + std::to_string(kMcfMaxIterations) +
                             " contractions: the skeleton is where it stopped");
    return c;
  } catch (const std::exception& e) {  // CGAL reports a failed precondition as an exception
    why = std::string("CGAL failed: ") + e.what();
    return std::nullopt;
  }
}

// The fallback chain's first two steps: MCF on the solid as repaired, then on an alpha wrap of it. Each step that
// cannot run says why in a warning; nullopt when neither gave a curve.
std::optional<Curve> curve_by_mcf(const Part& part, const SuggestOptions& options, SkeletonSuggestion& out) {
  const core::Mesh& solid = part.solid();
  const std::string first = part.repair.wrapped ? "the alpha wrap" : "the repaired mesh";
  // the repair has counted the crossings of the part's own surface; a wrap's are counted here
  std::string why = part.repair.wrapped ? remeshing_defect(solid)
                                        : remeshing_defect(solid, part.repair.fill_self_intersections, part.repair.self_intersections);
  if (why.empty())
    if (auto c = mcf_curve(solid, options, out, why)) return c;
  out.warnings.push_back("mean-curvature flow skipped on " + first + ": " + why);
  if (part.repair.wrapped) return std::nullopt;  // the wrap was the solid: nothing cleaner to try
  const double alpha = core::bounds(solid).diagonal() / kWrapAlphaDivisor;
  const core::Mesh wrap = alpha_wrap(solid, alpha, alpha / kWrapOffsetDivisor);
  why = remeshing_defect(wrap);
  if (why.empty())
    if (auto c = mcf_curve(wrap, options, out, why)) {
      out.method = "mean-curvature flow on an alpha wrap";
      out.warnings.push_back("the suggestion follows an alpha wrap of the part (alpha " + std::to_string(alpha) + " mm)");
      return c;
    }
  out.warnings.push_back("mean-curvature flow skipped on the alpha wrap: " + why);
  return std::nullopt;
}

// straight segments between kept curve vertices (Douglas-Peucker within the tolerance); curve vertices become
// nodes once
core::Skeleton straight_segments(const Curve& c, const std::vector<Chain>& chains, double tolerance) {
  std::map<int, int> node_of;
  core::Skeleton s;
  auto node = [&](int v) {
    auto [it, fresh] = node_of.emplace(v, static_cast<int>(s.nodes.size()));
    if (fresh) s.nodes.push_back(c.points[v]);
    return it->second;
  };
  for (const auto& ch : chains) {
    if (!ch.alive) continue;
    std::vector<bool> keep(ch.v.size(), false);
    keep.front() = keep.back() = true;
    straighten(c, ch, 0, ch.v.size() - 1, tolerance, keep);
    int prev = -1;
    for (std::size_t k = 0; k < ch.v.size(); ++k) {
      if (!keep[k]) continue;
      const int n = node(ch.v[k]);
      if (prev >= 0 && prev != n) s.segments.push_back({prev, n});
      prev = n;
    }
  }
  return s;
}

// MCF can leave a node on or just beyond the surface, at a sheet's edge or a thin wall: move it into the material,
// or drop it with its segments when no chord under it lands inside
void move_nodes_inside(const core::Mesh& solid, core::Skeleton& s, SkeletonSuggestion& out) {
  int moved = 0, lost = 0;
  double farthest = 0;
  std::vector<bool> outside(s.nodes.size(), false);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (const auto q = move_inside(solid, s.nodes[i])) {
      const double by = (*q - s.nodes[i]).norm();
      if (by > 0) ++moved, farthest = std::max(farthest, by);
      s.nodes[i] = *q;
    } else {
      outside[i] = true, ++lost;
    }
  }
  std::erase_if(s.segments, [&](const auto& seg) { return outside[seg[0]] || outside[seg[1]]; });
  if (moved)
    out.warnings.push_back(std::to_string(moved) + " node(s) moved into the solid, by up to " + std::to_string(farthest) + " mm");
  if (lost) out.warnings.push_back(std::to_string(lost) + " node(s) outside the solid dropped with their segments");
}

// nodes closer than the tolerance are one node (MCF leaves junctions as small clusters); the merged skeleton
// keeps the nodes its segments use, in first-use order
core::Skeleton merge_close_nodes(const core::Skeleton& s, double tolerance) {
  std::vector<int> into(s.nodes.size());
  std::iota(into.begin(), into.end(), 0);
  std::function<int(int)> root = [&](int i) { return into[i] == i ? i : into[i] = root(into[i]); };
  for (std::size_t k = 0; k < s.segments.size(); ++k)
    if (s.length(static_cast<int>(k)) < tolerance) {
      const int a = root(s.segments[k][0]), b = root(s.segments[k][1]);
      into[std::max(a, b)] = std::min(a, b);
    }
  std::vector<int> index(s.nodes.size(), -1);
  core::Skeleton merged;
  auto node_index = [&](int i) {
    const int r = root(i);
    if (index[r] < 0) index[r] = static_cast<int>(merged.nodes.size()), merged.nodes.push_back(s.nodes[r]);
    return index[r];
  };
  std::set<std::pair<int, int>> seen;
  for (const auto& seg : s.segments) {
    if (root(seg[0]) == root(seg[1])) continue;
    const int a = node_index(seg[0]), b = node_index(seg[1]);
    if (seen.insert(std::minmax(a, b)).second) merged.segments.push_back({a, b});
  }
  return merged;
}

// a compact part (a block, a cap) whose curve skeleton folds into one node: its longest span, or nothing when
// that span is no longer than a point
bool longest_span(const Curve& c, const core::Mesh& solid, double diagonal, core::Skeleton& merged) {
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    for (std::size_t j = i + 1; j < c.points.size(); ++j)
      if ((c.points[i] - c.points[j]).squaredNorm() > (c.points[a] - c.points[b]).squaredNorm()) a = i, b = j;
  const auto pa = move_inside(solid, c.points[a]), pb = move_inside(solid, c.points[b]);
  if (!pa || !pb || (*pa - *pb).norm() < 1e-3 * diagonal) return false;
  merged.nodes = {*pa, *pb};
  merged.segments = {{0, 1}};
  return true;
}

}  // namespace

SkeletonSuggestion suggest_skeleton(const Part& part, const SuggestOptions& options) {
  const MeshReport& r = part.report;
  if (!part.has_solid())
    throw core::InputError(part.file, "mesh",
                           "a suggested skeleton needs a closed mesh (" + std::to_string(r.boundary_edges) + " boundary, " +
                               std::to_string(r.non_manifold_edges) + " non-manifold edges, and repair was off); draw the "
                               "skeleton by hand");
  const core::Mesh& solid = part.solid();
  SkeletonSuggestion out;
  // the chain's last step: one principal axis through the centre of mass (false when it is shorter than 2 delta_d)
  auto try_axes = [&](const std::string& why) {
    SkeletonSuggestion a = out;
    a.skeleton = principal_axes_skeleton(solid, r.centre_of_mass, options.delta_d);
    a.method = "principal axis";
    a.warnings.push_back(why + ": the suggestion is one principal axis through the centre of mass");
    if (a.skeleton.segments.empty()) return false;
    a.skeleton.part_file = part.file;
    a.skeleton.part_sha256 = part.sha256;
    out = std::move(a);
    return true;
  };
  auto axes = [&](const std::string& why) {
    if (!try_axes(why))
      throw core::InputError(part.file, "mesh", why + ", and its principal axis is shorter than 2 delta_d: draw the skeleton by hand");
    return out;
  };
  if (principal_extents(solid, r.centre_of_mass)[0] <= options.opening_mm && try_axes("a compact part that fits between the fingers whole"))
    return out;
  // an open sheet the wrap closes far from its surface (a dome, a panel): any skeleton inside the wrap runs through
  // air, and the fingers can reach the sheet only at its rim
  if (part.repair.wrapped && part.repair.holes_left > 0 && part.repair.wrap_distance > 0.25 * options.opening_mm) {
    const Eigen::Vector3d e = r.bounds.size();
    char why[300];
    std::snprintf(why, sizeof why,
                  "%.0f x %.0f x %.0f mm, an open sheet whose closed stand-in stays %.0f mm off it: larger than the %.0f mm "
                  "gripper can grasp anywhere but its rim; draw the skeleton along the rim",
                  e.x(), e.y(), e.z(), part.repair.wrap_distance, options.opening_mm);
    throw core::InputError(part.file, "mesh", why);
  }
  if (!(r.volume > 0)) return axes("the solid encloses no volume");

  out.method = "mean-curvature flow";
  const std::optional<Curve> found = curve_by_mcf(part, options, out);
  if (!found) return axes("no surface mean-curvature flow could take");
  const Curve& c = *found;
  out.curve_vertices = static_cast<int>(c.points.size());
  std::vector<Chain> chains = trace_chains(c);
  if (chains.empty()) return axes("a compact part whose curve skeleton is a point");
  out.pruned_branches = prune_spurs(c, chains);

  std::vector<double> radii = c.radius;
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  out.median_radius = radii[radii.size() / 2];
  out.tolerance = options.tolerance > 0 ? options.tolerance : std::max(0.5, 0.5 * out.median_radius);

  core::Skeleton s = straight_segments(c, chains, out.tolerance);
  move_nodes_inside(solid, s, out);  // the solid generation checks the nodes against, whichever surface MCF ran on
  core::Skeleton merged = merge_close_nodes(s, out.tolerance);
  out.merged_nodes = merge_straight_runs(merged, out.tolerance, options.max_turn);
  if (merged.segments.empty()) {
    if (try_axes("a compact part whose curve skeleton folds into a point")) return out;
    if (!longest_span(c, solid, part.report.bounds.diagonal(), merged))
      throw core::InputError(part.file, "mesh", "the curve skeleton is a point (a compact part): draw the skeleton by hand");
    out.warnings.push_back("a compact part: the suggestion is its longest curve-skeleton span, one segment");
  }
  out.skeleton = std::move(merged);
  out.skeleton.part_file = part.file;
  out.skeleton.part_sha256 = part.sha256;
  return out;
}

}  // namespace pinch::geom
