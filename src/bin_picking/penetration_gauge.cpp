// True-mesh interpenetration by flooding the vertices that the intersection curve cuts off.
#include "penetration_gauge.h"

#include <algorithm>

namespace pinch::bin_picking {

PenetrationGauge::PenetrationGauge(const core::Mesh& mesh) : mesh_(mesh) {}

PenetrationGauge::Trees::Trees(const core::Mesh& mesh) : queries(mesh) {
  const int nv = static_cast<int>(mesh.vertices.size()), nt = static_cast<int>(mesh.triangles.size());
  first.assign(nv + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++first[t[k] + 1];
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  triangles.resize(first[nv]);
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) triangles[fill[mesh.triangles[t][k]]++] = t;
}

const PenetrationGauge::Trees& PenetrationGauge::trees() const {
  std::call_once(built_, [this] { trees_ = std::make_unique<const Trees>(mesh_); });
  return *trees_;
}

double PenetrationGauge::depth(const collide::SceneCollider& scene, const std::vector<Eigen::Isometry3d>& poses, int a,
                               int b) const {
  const core::Mesh& mesh = mesh_;
  const int nv = static_cast<int>(mesh.vertices.size()), nt = static_cast<int>(mesh.triangles.size());
  const auto pairs = scene.intersecting_triangles(a, b);
  double deepest = 0.0;
  if (pairs.empty()) return deepest;
  const Trees& trees = this->trees();
  const geom::MeshQueries& queries = trees.queries;
  std::vector<char> cut(nt), seen(nv);
  std::vector<int> stack, component;
  // The surface of `from` crosses `into` only in the triangles that intersect it, so the vertices joined by the
  // edges of the other triangles are all inside or all outside. Only the vertices of the cut triangles are tested
  // one by one; from each that lies inside, the component it belongs to (cut off by the intersection, so small) is
  // flooded and measured. The components outside are never flooded: one of them is the rest of the part.
  for (int side = 0; side < 2; ++side) {
    const int from = side ? b : a, into = side ? a : b;
    const Eigen::Isometry3d into_T_from = poses[into].inverse() * poses[from];
    std::fill(cut.begin(), cut.end(), 0);
    for (const auto& p : pairs) cut[p[side]] = 1;
    std::fill(seen.begin(), seen.end(), 0);
    for (const auto& p : pairs) {
      const int t = p[side];
      for (int k = 0; k < 3; ++k) {
        const int v0 = mesh.triangles[t][k];
        if (seen[v0]) continue;
        seen[v0] = 1;
        if (!queries.inside(into_T_from * mesh.vertices[v0])) continue;
        component.assign(1, v0);
        stack.assign(1, v0);
        while (!stack.empty()) {
          const int v = stack.back();
          stack.pop_back();
          for (int e = trees.first[v]; e < trees.first[v + 1]; ++e) {
            const int u = trees.triangles[e];
            if (cut[u]) continue;
            for (int c = 0; c < 3; ++c) {
              const int w = mesh.triangles[u][c];
              if (!seen[w]) seen[w] = 1, component.push_back(w), stack.push_back(w);
            }
          }
        }
        for (int w : component) {
          const Eigen::Vector3d q = into_T_from * mesh.vertices[w];
          if (w != v0 && !queries.inside(q)) continue;  // a vertex on the surface, within rounding
          deepest = std::max(deepest, queries.distance(q));
        }
      }
    }
  }
  return deepest;
}

}  // namespace pinch::bin_picking
