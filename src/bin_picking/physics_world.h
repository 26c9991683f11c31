// The Bullet world that piles are dropped in and picks are simulated in: metres inside, the hull-hull contact test,
// the ground plane and optional bin walls, and the part as a compound of its convex pieces.
#pragma once
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "hull_contact.h"
#include "pile_model_impl.h"

namespace pinch::bin_picking {

constexpr double kMetre = 1e-3;  // Bullet works in metres: its tolerances are tuned for bodies of 0.05 to 10 units
// Bullet's default collision margin is 4 cm: far too thick for parts of a few centimetres
constexpr double kMargin = 0.0005;

/// Bullet pose (m) to world_T_body (mm), and back.
Eigen::Isometry3d to_eigen(const btTransform& t);
btTransform to_bullet(const Eigen::Isometry3d& T);

struct PhysicsWorld {
  HullHullCreateFunc hull_hull;  // outlives the dispatcher that points to it
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;  ///< removed from the world before anything is freed
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;  ///< the children of part_shape
  btCompoundShape* part_shape = nullptr;                  ///< the part's convex pieces, body frame at its COM

  /// Gravity, the ground plane z = 0 and the walls if present, and the part's compound shape from `model`.
  PhysicsWorld(const PileModel::Impl& model, const core::BinWalls& walls);
  ~PhysicsWorld();
  /// A static body of `shape` (owned from now on) at `at`.
  btRigidBody* add_static(btCollisionShape* shape, const btTransform& at, double friction);
};

}  // namespace pinch::bin_picking
