// Contacts between two convex hulls for Bullet: the separating-axis test of Bullet's own hull-hull path, with its
// edge pairs pruned on the Gauss map (only pairs that form a face of the Minkowski difference can hold the axis of
// least overlap), which cuts the test from E_A * E_B projections to E_A * E_B sign tests and a few projections.
#pragma once
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/NarrowPhaseCollision/btDiscreteCollisionDetectorInterface.h>
#include <LinearMath/btTransform.h>

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

class btConvexPolyhedron;

namespace pinch::bin_picking {

/// A hull's vertices, face normals and edges (each with the normals of its two faces), in its local frame.
struct HullFeatures {
  struct Edge {
    int from, to;     ///< vertex indices
    int left, right;  ///< the two faces that share the edge
  };
  std::vector<Eigen::Vector3d> vertices, normals;
  std::vector<double> lowest, highest;  ///< the hull's own extent along each face normal (fixed in its frame)
  std::vector<Edge> edges;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< Bullet's m_localCenter
  bool valid = false;  ///< false when some edge does not join exactly two faces (then Bullet's own test is used)
};

/// Builds the features of a polyhedron made by btPolyhedralConvexShape::initializePolyhedralFeatures.
HullFeatures hull_features(const btConvexPolyhedron& hull);

/// What btPolyhedralContactClipping::findSeparatingAxis computes: false if an axis separates the hulls; otherwise
/// the axis of least overlap in world space (pointing from B towards A) and that overlap. When it is an edge-edge
/// axis, the contact between the two edges' lines is added to `result`, as Bullet does. `last_separating`, when
/// given, holds the axis (in A's frame) that separated the pair last time: it is tried first, and a pair that
/// stays apart costs one projection (temporal coherence; the answer is the same).
bool find_separating_axis(const HullFeatures& a, const HullFeatures& b, const btTransform& world_a,
                          const btTransform& world_b, btVector3& axis, double& depth,
                          btDiscreteCollisionDetectorInterface::Result* result, Eigen::Vector3d* last_separating = nullptr);

/// Registers this test for convex-hull pairs: CreateCollisionAlgorithm makes an algorithm that runs it and then
/// Bullet's own clipping of the hulls for the contact points. Keep it alive as long as the dispatcher.
class HullHullCreateFunc : public btCollisionAlgorithmCreateFunc {
 public:
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* a,
                                                 const btCollisionObjectWrapper* b) override;
  /// The features of a hull, built on first use (one pile runs on one thread).
  const HullFeatures& features(const btConvexPolyhedron* hull);

 private:
  std::unordered_map<const btConvexPolyhedron*, HullFeatures> cache_;
};

}  // namespace pinch::bin_picking
