// The Bullet world shared by pile drops and picks (physics_world.h).
#include "physics_world.h"

namespace pinch::bin_picking {

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  // Debian's Bullet is single precision: normalise in double so the pose is a rotation to 1e-16
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  const btVector3 p = t.getOrigin();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), p.z()) / kMetre;
  return T;
}

btTransform to_bullet(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d p = T.translation() * kMetre;
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(p.x(), p.y(), p.z()));
}

PhysicsWorld::PhysicsWorld(const PileModel::Impl& m, const core::BinWalls& walls) {
  // hull pairs by the separating-axis test with Gauss-map pruning (hull_contact.h): Bullet's answers, at a third of
  // the pile's time; contactTest (the pile's redrop check) still uses Bullet's own test
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, &hull_hull);
  world.setGravity(btVector3(0, 0, -9.81));
  // hull against hull by separating axes and clipping, not GJK/EPA: Debian's single-precision GJK misses some
  // deep overlaps of these flat-sided hulls (a point 5 mm inside a hull reported as no contact), and parts then
  // come to rest up to 6 mm inside each other
  world.getDispatchInfo().m_enableSatConvex = true;
  btTransform identity;
  identity.setIdentity();
  add_static(new btStaticPlaneShape(btVector3(0, 0, 1), 0), identity, 0.6);
  if (walls.present) {
    const double w = walls.half_width * kMetre, h = walls.height * kMetre, t = 0.01;
    for (int k = 0; k < 4; ++k) {
      btTransform at;
      at.setIdentity();
      const double s = (k % 2 ? 1 : -1) * (w + t);
      at.setOrigin(k < 2 ? btVector3(s, 0, h / 2) : btVector3(0, s, h / 2));
      add_static(new btBoxShape(k < 2 ? btVector3(t, w + 2 * t, h / 2) : btVector3(w + 2 * t, t, h / 2)), at, 0.6);
    }
  }
  part_shape = new btCompoundShape();
  for (const auto& points : m.hulls) {
    auto hull = std::make_unique<btConvexHullShape>(&points[0].getX(), points.size(), sizeof(btVector3));
    hull->initializePolyhedralFeatures();
    hull->setMargin(kMargin);
    part_shape->addChildShape(identity, hull.get());
    hulls.push_back(std::move(hull));
  }
  part_shape->setMargin(kMargin);
  shapes.emplace_back(part_shape);
}

PhysicsWorld::~PhysicsWorld() {
  for (int i = world.getNumConstraints() - 1; i >= 0; --i) world.removeConstraint(world.getConstraint(i));
  for (auto& b : bodies) world.removeRigidBody(b.get());
}

btRigidBody* PhysicsWorld::add_static(btCollisionShape* shape, const btTransform& at, double friction) {
  shape->setMargin(kMargin);
  shapes.emplace_back(shape);
  states.emplace_back(new btDefaultMotionState(at));
  bodies.emplace_back(new btRigidBody(btRigidBody::btRigidBodyConstructionInfo(0, states.back().get(), shape)));
  bodies.back()->setFriction(friction);
  world.addRigidBody(bodies.back().get());
  return bodies.back().get();
}

}  // namespace pinch::bin_picking
