// The box tree over a part's triangles (median splits) and the separating-axis test of a box against a triangle.
#include "triangle_tree.h"

#include <algorithm>
#include <cmath>

namespace pinch::collide {

namespace {
constexpr int kLeafTriangles = 4;
constexpr int kMaxDepth = 128;  // median splits: the depth is log2 of the triangles, far below this

// The box centred at the origin along the axes, half extents h, against the triangle (a, b, c) in the box's frame:
// separated along one of the 13 axes that can separate them (the box's 3, the triangle's normal, and the 9
// products of an edge with a box axis), or they meet.
bool triangle_meets_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& h) {
  for (int k = 0; k < 3; ++k)
    if (std::min({a[k], b[k], c[k]}) > h[k] || std::max({a[k], b[k], c[k]}) < -h[k]) return false;
  const Eigen::Vector3d e0 = b - a, e1 = c - b, e2 = a - c;
  const Eigen::Vector3d n = e0.cross(e1);
  if (std::abs(n.dot(a)) > h.dot(n.cwiseAbs())) return false;
  for (const Eigen::Vector3d& e : {e0, e1, e2})
    for (int k = 0; k < 3; ++k) {
      // e × (unit axis k): a zero axis separates nothing, and passes below
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[(k + 1) % 3] = e[(k + 2) % 3];
      axis[(k + 2) % 3] = -e[(k + 1) % 3];
      const double pa = axis.dot(a), pb = axis.dot(b), pc = axis.dot(c);
      const double r = h.dot(axis.cwiseAbs());
      if (std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r) return false;
    }
  return true;
}
}  // namespace

TriangleTree::TriangleTree(const core::Mesh& mesh) {
  tris_.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris_.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
  nodes_.reserve(2 * tris_.size() / kLeafTriangles + 2);
  if (!tris_.empty()) build(0, static_cast<int>(tris_.size()));
}

int TriangleTree::build(int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centres;
  for (int i = first; i < first + count; ++i) {
    for (const auto& v : tris_[i]) box.extend(v);
    centres.extend((tris_[i][0] + tris_[i][1] + tris_[i][2]) / 3.0);
  }
  nodes_[id].centre = box.center();
  nodes_[id].half = box.sizes() / 2.0;
  if (count <= kLeafTriangles) {
    nodes_[id].first = first, nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int mid = first + count / 2;
  std::nth_element(tris_.begin() + first, tris_.begin() + mid, tris_.begin() + first + count,
                   [axis](const auto& p, const auto& q) { return p[0][axis] + p[1][axis] + p[2][axis] < q[0][axis] + q[1][axis] + q[2][axis]; });
  build(first, mid - first);  // the first child is the next node
  const int right = build(mid, first + count - mid);
  nodes_[id].right = right;
  return id;
}

bool TriangleTree::meets_box(const Eigen::Isometry3d& part_T_box, const Eigen::Vector3d& half) const {
  if (nodes_.empty()) return false;
  const Eigen::Matrix3d R = part_T_box.linear(), Rt = R.transpose();
  const Eigen::Vector3d c = part_T_box.translation();
  const Eigen::Matrix3d A = R.cwiseAbs();
  const Eigen::Vector3d extent = A * half;  // the box's half extents along the part's axes
  std::array<int, 2 * kMaxDepth> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int id = stack[--top];
    const Node& n = nodes_[id];
    const Eigen::Vector3d d = n.centre - c;
    // the node's box against the box: separated along a part axis or along a box axis
    if ((d.cwiseAbs() - extent - n.half).maxCoeff() > 0.0) continue;
    const Eigen::Vector3d in_box = (Rt * d).cwiseAbs(), reach = A.transpose() * n.half;
    if ((in_box - half - reach).maxCoeff() > 0.0) continue;
    // the node's box wholly inside the box: so are its triangles (every node holds at least one)
    if ((in_box + reach - half).maxCoeff() <= 0.0) return true;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (triangle_meets_box(Rt * (tris_[i][0] - c), Rt * (tris_[i][1] - c), Rt * (tris_[i][2] - c), half)) return true;
      continue;
    }
    stack[top++] = n.right;
    stack[top++] = id + 1;
  }
  return false;
}

}  // namespace pinch::collide
