// The Gauss-map-pruned separating-axis test and the Bullet collision algorithm around it: see hull_contact.h.
#include "hull_contact.h"

#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <map>
#include <new>

namespace pinch::bin_picking {

namespace {
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 to_bullet(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}
}  // namespace

HullFeatures hull_features(const btConvexPolyhedron& hull) {
  HullFeatures f;
  for (int v = 0; v < hull.m_vertices.size(); ++v) f.vertices.push_back(to_eigen(hull.m_vertices[v]));
  f.centre = to_eigen(hull.m_localCenter);
  std::map<std::pair<int, int>, std::vector<int>> faces_of;
  for (int i = 0; i < hull.m_faces.size(); ++i) {
    const btFace& face = hull.m_faces[i];
    f.normals.push_back(Eigen::Vector3d(face.m_plane[0], face.m_plane[1], face.m_plane[2]).normalized());
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (const auto& v : f.vertices) lo = std::min(lo, f.normals.back().dot(v)), hi = std::max(hi, f.normals.back().dot(v));
    f.lowest.push_back(lo);
    f.highest.push_back(hi);
    const int n = face.m_indices.size();
    for (int k = 0; k < n; ++k) {
      const int a = face.m_indices[k], b = face.m_indices[(k + 1) % n];
      faces_of[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  }
  f.valid = !f.vertices.empty() && !f.normals.empty();
  for (const auto& [ends, faces] : faces_of) {
    if (faces.size() != 2 || faces[0] == faces[1]) {
      f.valid = false;
      continue;
    }
    // an edge between two coplanar faces (Bullet left them unmerged) is no edge of the solid: its arc is a point
    if (f.normals[faces[0]].dot(f.normals[faces[1]]) > 1 - 1e-9) continue;
    f.edges.push_back({ends.first, ends.second, faces[0], faces[1]});
  }
  return f;
}

namespace {
// the extent of a point set along an axis, and where it is reached
struct Extent {
  double lo = std::numeric_limits<double>::max(), hi = -std::numeric_limits<double>::max();
  int ilo = 0, ihi = 0;
};

Extent extent(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis) {
  Extent e;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double d = axis.dot(points[k]);
    if (d < e.lo) e.lo = d, e.ilo = static_cast<int>(k);
    if (d > e.hi) e.hi = d, e.ihi = static_cast<int>(k);
  }
  return e;
}

bool apart(const Extent& ea, const Extent& eb) { return ea.hi < eb.lo || eb.hi < ea.lo; }

// a known extent [lo, hi] along n, seen along -n when the axis is flipped to face B's side
Extent known(double lo, double hi, bool flip) {
  Extent e;
  e.lo = flip ? -hi : lo;
  e.hi = flip ? -lo : hi;
  return e;
}

// Bullet's TestSepAxis over the face normals and the Gauss-map-pruned edge pairs, everything in A's frame
class AxisSearch {
 public:
  AxisSearch(const HullFeatures& a, const HullFeatures& b, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
      : a_(a), b_(b), t_(t) {
    vb_.resize(b.vertices.size());
    nb_.resize(b.normals.size());
    for (std::size_t k = 0; k < b.vertices.size(); ++k) vb_[k] = R * b.vertices[k] + t;
    for (std::size_t k = 0; k < b.normals.size(); ++k) nb_[k] = R * b.normals[k];
    delta_ = a.centre - (R * b.centre + t);  // Bullet's DeltaC2: from B's centre to A's
  }
  const std::vector<Eigen::Vector3d>& vb() const { return vb_; }
  const Eigen::Vector3d& delta() const { return delta_; }

  // false, with the axis in separating(), if some axis separates the hulls
  bool overlap() { return face_axes_a() && face_axes_b() && edge_axes(); }
  const Eigen::Vector3d& separating() const { return separating_; }

  double best = std::numeric_limits<double>::max();
  Eigen::Vector3d best_axis = Eigen::Vector3d::UnitZ();
  int best_edge_a = -1, best_edge_b = -1;
  Eigen::Vector3d witness_a = Eigen::Vector3d::Zero(), witness_b = Eigen::Vector3d::Zero();

 private:
  // both hulls' extents along the axis; false if they are apart. A hull's extent along its own face normal is
  // known (HullFeatures::lowest and highest), so only the other hull is projected; the witness vertex on the known
  // side is found only when the axis becomes the best
  bool consider(const Eigen::Vector3d& axis, Extent ea, Extent eb, int edge_a, int edge_b, bool find_a, bool find_b) {
    if (apart(ea, eb)) {
      separating_ = axis;
      return false;
    }
    const double d0 = ea.hi - eb.lo, d1 = eb.hi - ea.lo;
    const double d = std::min(d0, d1);
    if (d < best) {
      if (find_a) ea = extent(a_.vertices, axis);
      if (find_b) eb = extent(vb_, axis);
      best = d;
      best_axis = axis;
      best_edge_a = edge_a;
      best_edge_b = edge_b;
      witness_a = d0 < d1 ? a_.vertices[ea.ihi] : a_.vertices[ea.ilo];
      witness_b = d0 < d1 ? vb_[eb.ilo] : vb_[eb.ihi];
    }
    return true;
  }
  bool face_axes_a() {
    for (std::size_t k = 0; k < a_.normals.size(); ++k) {
      const bool flip = delta_.dot(a_.normals[k]) < 0;
      const Eigen::Vector3d axis = flip ? -a_.normals[k] : a_.normals[k];
      if (!consider(axis, known(a_.lowest[k], a_.highest[k], flip), extent(vb_, axis), -1, -1, true, false)) return false;
    }
    return true;
  }
  bool face_axes_b() {
    for (std::size_t k = 0; k < nb_.size(); ++k) {
      // B's extent along its own normal, moved into A's frame by the offset of B's origin
      const bool flip = delta_.dot(nb_[k]) < 0;
      const Eigen::Vector3d axis = flip ? -nb_[k] : nb_[k];
      const double shift = nb_[k].dot(t_);
      if (!consider(axis, extent(a_.vertices, axis), known(b_.lowest[k] + shift, b_.highest[k] + shift, flip), -1, -1, false, true))
        return false;
    }
    return true;
  }
  // edge pairs: only those whose arcs on the Gauss map cross (A's arc between its two face normals, B's between
  // its two negated normals) form a face of the Minkowski difference; the others cannot give the least overlap
  bool edge_axes() {
    for (std::size_t i = 0; i < a_.edges.size(); ++i) {
      const auto& ea = a_.edges[i];
      const Eigen::Vector3d& n1 = a_.normals[ea.left];
      const Eigen::Vector3d& n2 = a_.normals[ea.right];
      const Eigen::Vector3d n2_x_n1 = n2.cross(n1);
      const Eigen::Vector3d dir_a = a_.vertices[ea.to] - a_.vertices[ea.from];
      for (std::size_t j = 0; j < b_.edges.size(); ++j) {
        const auto& eb = b_.edges[j];
        const Eigen::Vector3d c = -nb_[eb.left], d = -nb_[eb.right];
        const double cba = c.dot(n2_x_n1), dba = d.dot(n2_x_n1);
        if (cba * dba >= 0) continue;
        const Eigen::Vector3d d_x_c = d.cross(c);
        const double adc = n1.dot(d_x_c), bdc = n2.dot(d_x_c);
        if (adc * bdc >= 0 || cba * bdc <= 0) continue;
        Eigen::Vector3d axis = dir_a.cross(vb_[eb.to] - vb_[eb.from]);
        const double length = axis.norm();
        if (length < 1e-12 * dir_a.norm()) continue;
        axis /= length;
        if (delta_.dot(axis) < 0) axis = -axis;
        if (!consider(axis, extent(a_.vertices, axis), extent(vb_, axis), static_cast<int>(i), static_cast<int>(j), false, false))
          return false;
      }
    }
    return true;
  }

  const HullFeatures &a_, &b_;
  const Eigen::Vector3d t_;
  // B's vertices and normals moved into A's frame once; reused by the next search on this thread
  static thread_local std::vector<Eigen::Vector3d> vb_, nb_;
  Eigen::Vector3d delta_, separating_;
};
thread_local std::vector<Eigen::Vector3d> AxisSearch::vb_, AxisSearch::nb_;

// Bullet's edge-edge contact: the closest points of the two edges' lines through the witnesses (in A's frame)
void add_edge_contact(const AxisSearch& s, const HullFeatures& a, const HullFeatures& b, const Eigen::Matrix3d& Ra,
                      const Eigen::Vector3d& ta, btDiscreteCollisionDetectorInterface::Result* result) {
  const auto& vb = s.vb();
  const Eigen::Vector3d da = (a.vertices[a.edges[s.best_edge_a].to] - a.vertices[a.edges[s.best_edge_a].from]).normalized();
  const Eigen::Vector3d db = (vb[b.edges[s.best_edge_b].to] - vb[b.edges[s.best_edge_b].from]).normalized();
  const Eigen::Vector3d w = s.witness_b - s.witness_a;
  const double ab = da.dot(db), aw = da.dot(w), bw = db.dot(w), denom = 1 - ab * ab;
  const double sa = denom == 0 ? 0 : (aw - bw * ab) / denom, sb = sa * ab - bw;
  Eigen::Vector3d gap = w - da * sa + db * sb;
  const double distance = gap.norm();
  if (distance * distance > SIMD_EPSILON) {
    gap /= distance;
    if (gap.dot(s.delta()) < 0) gap = -gap;
    const Eigen::Vector3d on_b = s.witness_b + db * sb;
    result->addContactPoint(to_bullet(Ra * gap), to_bullet(Ra * on_b + ta), btScalar(-distance));
  }
}
}  // namespace

bool find_separating_axis(const HullFeatures& a, const HullFeatures& b, const btTransform& world_a,
                          const btTransform& world_b, btVector3& axis_out, double& depth_out,
                          btDiscreteCollisionDetectorInterface::Result* result, Eigen::Vector3d* last_separating) {
  const Eigen::Matrix3d Ra = to_eigen(world_a.getBasis()), Rb = to_eigen(world_b.getBasis());
  const Eigen::Vector3d ta = to_eigen(world_a.getOrigin()), tb = to_eigen(world_b.getOrigin());
  AxisSearch s(a, b, Ra.transpose() * Rb, Ra.transpose() * (tb - ta));  // B's axes and origin in A's frame
  if (last_separating && !last_separating->isZero()) {
    if (apart(extent(a.vertices, *last_separating), extent(s.vb(), *last_separating))) return false;
    last_separating->setZero();
  }
  if (!s.overlap()) {
    if (last_separating) *last_separating = s.separating();
    return false;
  }
  if (s.best_edge_a >= 0 && result) add_edge_contact(s, a, b, Ra, ta, result);
  axis_out = to_bullet(Ra * s.best_axis);
  depth_out = s.best;
  return true;
}

namespace {
// Bullet's polyhedral path of btConvexConvexAlgorithm (its SAT branch), with the axis from find_separating_axis
class HullHullAlgorithm : public btCollisionAlgorithm {
 public:
  HullHullAlgorithm(const btCollisionAlgorithmConstructionInfo& info, HullHullCreateFunc& owner)
      : btCollisionAlgorithm(info), owner_(owner), manifold_(info.m_manifold) {}
  ~HullHullAlgorithm() override {
    if (own_ && manifold_) m_dispatcher->releaseManifold(manifold_);
  }
  void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b, const btDispatcherInfo&,
                        btManifoldResult* out) override {
    if (!manifold_) {
      manifold_ = m_dispatcher->getNewManifold(a->getCollisionObject(), b->getCollisionObject());
      own_ = true;
    }
    out->setPersistentManifold(manifold_);
    const auto* hull_a = static_cast<const btPolyhedralConvexShape*>(a->getCollisionShape())->getConvexPolyhedron();
    const auto* hull_b = static_cast<const btPolyhedralConvexShape*>(b->getCollisionShape())->getConvexPolyhedron();
    if (!hull_a || !hull_b) return;
    // a pair's algorithm sees the same two child shapes each step; looked up again only if they change
    if (hull_a != hull_a_ || hull_b != hull_b_) {
      hull_a_ = hull_a, hull_b_ = hull_b;
      features_a_ = &owner_.features(hull_a), features_b_ = &owner_.features(hull_b);
      last_separating_.setZero();
    }
    btVector3 axis;
    bool found;
    if (features_a_->valid && features_b_->valid) {
      double depth;
      found = find_separating_axis(*features_a_, *features_b_, a->getWorldTransform(), b->getWorldTransform(), axis, depth,
                                   out, &last_separating_);
    } else {
      found = btPolyhedralContactClipping::findSeparatingAxis(*hull_a, *hull_b, a->getWorldTransform(),
                                                              b->getWorldTransform(), axis, *out);
    }
    if (found) {
      const btScalar threshold = manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold;
      // scratch polygons, per thread rather than per pair: the algorithm must fit Bullet's pool blocks
      thread_local btVertexArray vertices_1, vertices_2;
      vertices_1.resize(0);
      btPolyhedralContactClipping::clipHullAgainstHull(axis, *hull_a, *hull_b, a->getWorldTransform(), b->getWorldTransform(),
                                                       btScalar(-1e30) - threshold, threshold, vertices_1, vertices_2, *out);
    }
    if (own_) out->refreshContactPoints();
  }
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&, btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_ && own_) manifolds.push_back(manifold_);
  }

 private:
  HullHullCreateFunc& owner_;
  btPersistentManifold* manifold_;
  bool own_ = false;
  const btConvexPolyhedron* hull_a_ = nullptr;
  const btConvexPolyhedron* hull_b_ = nullptr;
  const HullFeatures* features_a_ = nullptr;
  const HullFeatures* features_b_ = nullptr;
  Eigen::Vector3d last_separating_ = Eigen::Vector3d::Zero();
};
}  // namespace

btCollisionAlgorithm* HullHullCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                                   const btCollisionObjectWrapper*, const btCollisionObjectWrapper*) {
  // Bullet's pool hands out blocks of its largest built-in algorithm's size without checking the size asked for
  static_assert(sizeof(HullHullAlgorithm) <= sizeof(btConvexConvexAlgorithm), "bigger than Bullet's pool blocks");
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullHullAlgorithm));
  return new (memory) HullHullAlgorithm(info, *this);
}

const HullFeatures& HullHullCreateFunc::features(const btConvexPolyhedron* hull) {
  auto it = cache_.find(hull);
  if (it == cache_.end()) it = cache_.emplace(hull, hull_features(*hull)).first;
  return it->second;
}

}  // namespace pinch::bin_picking
