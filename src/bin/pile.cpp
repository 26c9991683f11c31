// Bullet pile simulation with compound convex-hull shapes built from the skeleton.
#include "pinch/bin/pile.h"

#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "pinch/collide/scene_collider.h"
#include "pinch/geom/cross_section.h"

namespace pinch::bin {

std::vector<std::vector<Eigen::Vector3d>> skeleton_convex_pieces(const core::Mesh& mesh, const core::Skeleton& skel,
                                                                 double max_piece_length) {
  struct Piece { Eigen::Vector3d a, b; };
  std::vector<Piece> pieces;
  for (int i = 0; i < static_cast<int>(skel.segments.size()); ++i) {
    const Eigen::Vector3d a = skel.nodes[skel.segments[i][0]], b = skel.nodes[skel.segments[i][1]];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_piece_length)));
    for (int k = 0; k < n; ++k) pieces.push_back({a + (b - a) * (double(k) / n), a + (b - a) * (double(k + 1) / n)});
  }
  // the surface sampled every 3 mm or closer, not only its vertices: a CAD mesh has none along a flat shank
  std::vector<Eigen::Vector3d> samples = mesh.vertices;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    const int n = static_cast<int>(std::ceil(std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / 3.0));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) samples.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
  }
  std::vector<std::vector<Eigen::Vector3d>> out(pieces.size());
  for (const auto& v : samples) {
    std::size_t best = 0;
    double bd = 1e300;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const Eigen::Vector3d ab = pieces[p].b - pieces[p].a;
      const double t = std::clamp((v - pieces[p].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double d = (pieces[p].a + t * ab - v).squaredNorm();
      if (d < bd) { bd = d; best = p; }
    }
    out[best].push_back(v);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& c) { return c.size() < 4; }), out.end());
  return out;
}

namespace {
constexpr double kMetre = 1e-3;  // Bullet works in metres: its tolerances are tuned for bodies of 0.05 to 10 units

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  // Debian's Bullet is single precision: normalise in double so the pose is a rotation to 1e-16
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  const btVector3 p = t.getOrigin();
  T.translation() = Eigen::Vector3d(p.x(), p.y(), p.z()) / kMetre;
  return T;
}
}  // namespace

core::Pile simulate_pile(const core::Mesh& mesh, const core::Skeleton& skeleton, const Eigen::Vector3d& com,
                         const core::PileSpec& spec) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  gDeactivationTime = 0.5;  // s below the sleeping thresholds before a body sleeps (Bullet's default: 2 s)

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btMotionState>> states;
  // Bullet's default collision margin is 4 cm: far too thick for parts of a few centimetres
  constexpr double kMargin = 0.0005;
  auto add_static = [&](btCollisionShape* shape, const btTransform& at) {
    shape->setMargin(kMargin);
    shapes.emplace_back(shape);
    states.emplace_back(new btDefaultMotionState(at));
    bodies.emplace_back(new btRigidBody(btRigidBody::btRigidBodyConstructionInfo(0, states.back().get(), shape)));
    bodies.back()->setFriction(0.6);
    world.addRigidBody(bodies.back().get());
  };
  btTransform identity;
  identity.setIdentity();
  add_static(new btStaticPlaneShape(btVector3(0, 0, 1), 0), identity);
  if (spec.walls.present) {
    const double w = spec.walls.half_width * kMetre, h = spec.walls.height * kMetre, t = 0.01;
    for (int k = 0; k < 4; ++k) {
      btTransform at;
      at.setIdentity();
      const double s = (k % 2 ? 1 : -1) * (w + t);
      at.setOrigin(k < 2 ? btVector3(s, 0, h / 2) : btVector3(0, s, h / 2));
      add_static(new btBoxShape(k < 2 ? btVector3(t, w + 2 * t, h / 2) : btVector3(w + 2 * t, t, h / 2)), at);
    }
  }

  // the part as a compound of convex hulls, in a body frame at its centre of mass (axes as the part frame)
  auto* compound = new btCompoundShape();
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  for (const auto& piece : skeleton_convex_pieces(mesh, skeleton)) {
    btConvexHullShape cloud;
    for (const auto& v : piece) cloud.addPoint(btVector3((v.x() - com.x()) * kMetre, (v.y() - com.y()) * kMetre, (v.z() - com.z()) * kMetre), false);
    cloud.setMargin(0.0);  // btShapeHull samples support points including the margin
    cloud.recalcLocalAabb();
    // a few dozen hull vertices instead of hundreds of cluster points: contact queries cost per support vertex
    btShapeHull reduced(&cloud);
    reduced.buildHull(0.0);
    auto hull = std::make_unique<btConvexHullShape>(&reduced.getVertexPointer()->getX(), reduced.numVertices(), sizeof(btVector3));
    hull->setMargin(kMargin);
    compound->addChildShape(identity, hull.get());
    hulls.push_back(std::move(hull));
  }
  compound->setMargin(kMargin);
  shapes.emplace_back(compound);
  const btScalar mass = 0.3;  // kg; only ratios matter here
  btVector3 inertia;
  compound->calculateLocalInertia(mass, inertia);

  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double part_radius = core::bounds(mesh).diagonal() / 2;
  double top = 0.0;
  std::vector<btRigidBody*> parts;
  for (int i = 0; i < spec.count; ++i) {
    const double r = spec.drop_radius * std::sqrt(uni(rng)), a = 2 * M_PI * uni(rng);
    const Eigen::Quaterniond q = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    btTransform at;
    at.setOrigin(btVector3(r * std::cos(a), r * std::sin(a), top + spec.drop_clearance + part_radius) * kMetre);
    at.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    states.emplace_back(new btDefaultMotionState(at));
    btRigidBody::btRigidBodyConstructionInfo info(mass, states.back().get(), compound, inertia);
    info.m_friction = 0.5;
    info.m_restitution = 0.1;
    info.m_linearDamping = 0.1;
    info.m_angularDamping = 0.3;
    bodies.emplace_back(new btRigidBody(info));
    // parts at rest sleep (Bullet wakes them when touched), so only the settling neighbourhood costs time
    bodies.back()->setSleepingThresholds(0.02, 0.5);
    world.addRigidBody(bodies.back().get());
    parts.push_back(bodies.back().get());
    // settle: every part slower than 20 mm/s and 0.5 rad/s for 0.1 s (a pile never stops jittering entirely),
    // or 3 s of simulated time
    int calm = 0;
    for (int step = 0; step < 720 && calm < 24; ++step) {
      world.stepSimulation(1.0 / 240.0, 0);
      bool still = true;
      for (auto* b : parts) still &= b->getLinearVelocity().length() < 0.02 && b->getAngularVelocity().length() < 0.5;
      calm = still ? calm + 1 : 0;
    }
    for (auto* b : parts) {
      btVector3 lo, hi;
      b->getAabb(lo, hi);
      top = std::max(top, hi.z() / kMetre);
    }
  }
  core::Pile pile;
  pile.spec = spec;
  const Eigen::Isometry3d body_T_part(Eigen::Translation3d(-com));
  for (auto* b : parts) pile.poses.push_back(to_eigen(b->getWorldTransform()) * body_T_part);
  for (auto& b : bodies) world.removeRigidBody(b.get());
  return pile;
}

namespace {
// closest point on triangle (a, b, c) to p, by the regions of the triangle's Voronoi diagram
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distance_to_surface(const core::Mesh& m, const Eigen::Vector3d& p) {
  double best = 1e300;
  for (const auto& f : m.triangles)
    best = std::min(best, (closest_on_triangle(p, m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]) - p).squaredNorm());
  return std::sqrt(best);
}
}  // namespace

void measure_penetration(const core::Mesh& mesh, core::Pile& pile) {
  const collide::SceneCollider scene(mesh, pile.poses, core::GripperSpec{});
  const core::Bounds box = core::bounds(mesh);
  pile.max_penetration = 0.0;
  pile.touching_pairs = 0;
  for (int i = 0; i < static_cast<int>(pile.poses.size()); ++i)
    for (int j : scene.parts_touching(i)) {
      if (j <= i) continue;
      ++pile.touching_pairs;
      // depth: the deepest vertex of either part inside the other, as its exact distance to that part's surface
      for (const auto [from, into] : {std::pair{i, j}, std::pair{j, i}}) {
        const Eigen::Isometry3d into_T_from = pile.poses[into].inverse() * pile.poses[from];
        for (const auto& v : mesh.vertices) {
          const Eigen::Vector3d p = into_T_from * v;
          if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) continue;
          if (geom::is_inside(mesh, p)) pile.max_penetration = std::max(pile.max_penetration, distance_to_surface(mesh, p));
        }
      }
    }
}

}  // namespace pinch::bin
