// Bullet pile simulation with compound convex-hull shapes built from the skeleton.
#include "pinch/bin/pile.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <random>

#include "hull_contact.h"
#include "pinch/collide/scene_collider.h"
#include "penetration_gauge.h"

namespace pinch::bin {

namespace {
struct Piece { Eigen::Vector3d a, b; };  // a stretch of skeleton, part frame, mm

std::vector<std::array<Eigen::Vector3d, 2>> pieces_ends(const std::vector<Piece>& pieces) {
  std::vector<std::array<Eigen::Vector3d, 2>> ends;
  for (const auto& p : pieces) ends.push_back({p.a, p.b});
  return ends;
}

// volume of the convex hull of a cloud, mm^3 (0 for a flat or tiny cloud)
double hull_volume(const std::vector<Eigen::Vector3d>& cloud) {
  btConvexHullComputer hull;
  hull.compute(&cloud[0].x(), sizeof(Eigen::Vector3d), static_cast<int>(cloud.size()), 0, 0);
  double volume = 0.0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3 o = hull.vertices[first->getSourceVertex()];
    for (const auto* e = first->getNextEdgeOfFace(); e->getTargetVertex() != first->getSourceVertex();
         e = e->getNextEdgeOfFace()) {
      const btVector3 b = hull.vertices[e->getSourceVertex()], c = hull.vertices[e->getTargetVertex()];
      volume += o.dot(b.cross(c)) / 6.0;
    }
  }
  return std::abs(volume);
}
}  // namespace

void merge_adjacent_pieces(std::vector<std::vector<Eigen::Vector3d>>& clouds,
                           const std::vector<std::array<Eigen::Vector3d, 2>>& ends, int max_pieces) {
  const int n = static_cast<int>(clouds.size());
  if (n <= max_pieces) return;
  // two pieces are neighbours when they share an end (a node, or a cut within a segment): only neighbours merge,
  // so a merged hull never bridges a bore or the gap between two limbs
  std::vector<std::vector<char>> touching(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (const auto& p : ends[i])
        for (const auto& q : ends[j]) touching[i][j] = touching[j][i] |= (p - q).norm() < 1e-9;
  std::vector<double> volume(n);
  for (int i = 0; i < n; ++i) volume[i] = hull_volume(clouds[i]);
  std::vector<char> alive(n, 1);
  // the price of merging two: the volume their joint hull adds beyond their own (what the merge fills in)
  std::vector<std::vector<double>> price(n, std::vector<double>(n, 0.0));
  auto joint = [&](int i, int j) {
    std::vector<Eigen::Vector3d> both = clouds[i];
    both.insert(both.end(), clouds[j].begin(), clouds[j].end());
    return both;
  };
  auto reprice = [&](int i, int j) { price[i][j] = price[j][i] = hull_volume(joint(i, j)) - volume[i] - volume[j]; };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (touching[i][j]) reprice(i, j);
  for (int left = n; left > max_pieces; --left) {
    int bi = -1, bj = -1;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (alive[i] && alive[j] && touching[i][j] && (bi < 0 || price[i][j] < price[bi][bj])) bi = i, bj = j;
    if (bi < 0) break;  // what is left has no neighbours (a skeleton in several pieces)
    clouds[bi] = joint(bi, bj);
    clouds[bj].clear();
    alive[bj] = 0;
    volume[bi] = hull_volume(clouds[bi]);
    for (int k = 0; k < n; ++k) {
      touching[bi][k] = touching[k][bi] |= touching[bj][k];
      touching[bj][k] = touching[k][bj] = 0;
    }
    touching[bi][bi] = 0;
    for (int k = 0; k < n; ++k)
      if (alive[k] && touching[bi][k]) reprice(bi, k);
  }
  clouds.erase(std::remove_if(clouds.begin(), clouds.end(), [](const auto& c) { return c.empty(); }), clouds.end());
}

std::vector<std::vector<Eigen::Vector3d>> skeleton_convex_pieces(const core::Mesh& mesh, const core::Skeleton& skel,
                                                                 double max_piece_length, int max_pieces) {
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
  // each piece's cloud holds its own stretch of skeleton too: the surface samples nearest to a piece may be two
  // separate sheets (the outside of the big end and its bore), and the hull of those alone leaves the wall between
  // them uncovered; with the skeleton inside, the hull reaches from the surface in to the skeleton
  std::vector<std::vector<Eigen::Vector3d>> out(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (int k = 0; k <= 4; ++k) out[p].push_back(pieces[p].a + (pieces[p].b - pieces[p].a) * (k / 4.0));
  // a sample joins its nearest piece and every piece within 3 mm (the sample spacing) of that distance: the
  // pieces overlap a little, so no sliver between two pieces' samples is left out of both hulls
  std::vector<double> dist(pieces.size());
  for (const auto& v : samples) {
    double nearest = 1e300;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const Eigen::Vector3d ab = pieces[p].b - pieces[p].a;
      const double t = std::clamp((v - pieces[p].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dist[p] = (pieces[p].a + t * ab - v).norm();
      nearest = std::min(nearest, dist[p]);
    }
    for (std::size_t p = 0; p < pieces.size(); ++p)
      if (dist[p] <= nearest + 3.0) out[p].push_back(v);
  }
  merge_adjacent_pieces(out, pieces_ends(pieces), max_pieces);
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& c) { return c.size() < 9; }), out.end());
  return out;
}

namespace {
constexpr double kMetre = 1e-3;  // Bullet works in metres: its tolerances are tuned for bodies of 0.05 to 10 units
constexpr double kMaxHullOverlap = 1.0;  // mm: deepest overlap of a resting part's hulls with the pile's or the ground
// mm: deepest true-mesh interpenetration of a resting part with the pile. The hulls are reduced to 32 support
// points, which cut the corners of round parts (a bolt's head) by more than kMaxHullOverlap.
constexpr double kMaxMeshPenetration = 1.4;
constexpr int kMaxDrops = 8;             // tries per part before a deeper overlap is accepted
constexpr int kHullDirections = 32;      // support directions that define each convex piece's reduced hull
constexpr double kStep = 1.0 / 120.0;    // s: Bullet time step (1/240 cost 2.6x the time for the same piles)
constexpr int kCalmSteps = 12;           // steps (0.1 s) a new part must stay slow before it is frozen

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
  HullHullCreateFunc hull_hull;  // outlives the dispatcher that points to it
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  // hull pairs by the separating-axis test with Gauss-map pruning (hull_contact.h): Bullet's answers, at a third of
  // the pile's time; contactTest below (the redrop check) still uses Bullet's own test
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, &hull_hull);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81));
  // hull against hull by separating axes and clipping, not GJK/EPA: Debian's single-precision GJK misses some
  // deep overlaps of these flat-sided hulls (a point 5 mm inside a hull reported as no contact), and parts then
  // come to rest up to 6 mm inside each other
  world.getDispatchInfo().m_enableSatConvex = true;
  
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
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
    std::vector<double> coords;
    coords.reserve(piece.size() * 3);
    for (const auto& v : piece)
      for (int k = 0; k < 3; ++k) coords.push_back((v[k] - com[k]) * kMetre);
    // the exact hull of the piece first (hundreds of vertices on the big end's curves)
    btConvexHullComputer exact;
    exact.compute(coords.data(), 3 * sizeof(double), static_cast<int>(piece.size()), 0, 0);
    const btConvexHullShape full(&exact.vertices[0].getX(), exact.vertices.size(), sizeof(btVector3));
    // then its support points in 32 evenly spread directions: separating-axis tests cost faces times edges, and
    // 32 directions keep true-mesh overlaps in the pile under 1.5 mm (64 cost twice the time for 0.3 mm less)
    std::vector<double> support;
    for (int k = 0; k < kHullDirections; ++k) {
      const double z = 1 - 2 * (k + 0.5) / kHullDirections, r = std::sqrt(1 - z * z), a = k * 2.39996322972865332;
      const btVector3 v = full.localGetSupportingVertexWithoutMargin(btVector3(std::cos(a) * r, std::sin(a) * r, z));
      for (int c = 0; c < 3; ++c) support.push_back(v[c]);
    }
    btConvexHullComputer reduced;
    reduced.compute(support.data(), 3 * sizeof(double), kHullDirections, 0, 0);
    auto hull = std::make_unique<btConvexHullShape>(&reduced.vertices[0].getX(), reduced.vertices.size(), sizeof(btVector3));
    hull->initializePolyhedralFeatures();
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
  const PenetrationGauge gauge(mesh);
  const collide::PartModel model(mesh);
  const Eigen::Isometry3d body_T_part(Eigen::Translation3d(-com));
  std::vector<Eigen::Isometry3d> resting;  // world_T_part of the parts frozen so far
  // the new part's deepest true-mesh interpenetration with the resting ones, mm
  auto mesh_penetration = [&](const btRigidBody& body) {
    std::vector<Eigen::Isometry3d> poses = resting;
    poses.push_back(to_eigen(body.getWorldTransform()) * body_T_part);
    const collide::SceneCollider scene(model, poses, core::GripperSpec{});
    const int n = static_cast<int>(resting.size());
    double d = 0.0;
    for (int j : scene.parts_touching(n)) d = std::max(d, gauge.depth(scene, poses, j, n));
    return d;
  };
  double top = 0.0;
  std::vector<btRigidBody*> parts;
  int redrops = 0;
  for (int i = 0; i < spec.count; ++i) {
    for (int attempt = 0;; ++attempt) {
      const double r = spec.drop_radius * std::sqrt(uni(rng)), a = 2 * M_PI * uni(rng);
      const Eigen::Quaterniond q = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
      btTransform at;
      at.setOrigin(btVector3(r * std::cos(a), r * std::sin(a), top + spec.drop_clearance + part_radius) * kMetre);
      at.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
      auto state = std::make_unique<btDefaultMotionState>(at);
      btRigidBody::btRigidBodyConstructionInfo info(mass, state.get(), compound, inertia);
      info.m_friction = 0.5;
      info.m_restitution = 0.1;
      info.m_linearDamping = 0.1;
      info.m_angularDamping = 0.3;
      auto body = std::make_unique<btRigidBody>(info);
      world.addRigidBody(body.get());
      // settle the new part: slower than 20 mm/s and 0.5 rad/s for 0.1 s, or 3 s of simulated time. The parts
      // below are frozen (static) once they have settled: the new part comes to rest on them as on terrain. Left
      // dynamic, the whole pile is one Bullet island that never sleeps while a part is moving, and each step costs
      // every contact in the pile (6,000 manifolds and 18 s per 25-part pile, against about a second frozen).
      int calm = 0;
      for (int step = 0; step < 360 && calm < kCalmSteps; ++step) {
        world.stepSimulation(kStep, 0);
        const bool still = body->getLinearVelocity().length() < 0.02 && body->getAngularVelocity().length() < 0.5;
        calm = still ? calm + 1 : 0;
      }
      // Bullet sometimes lets a falling part wedge deep into another's hulls (11 mm seen) and rest there. Such a
      // drop is thrown away and made again from the next random pose, so that resting hulls overlap by at most
      // kMaxHullOverlap and true meshes by at most kMaxMeshPenetration; after kMaxDrops tries the last one is kept
      // (the true-mesh depth is reported either way).
      struct Deepest : btCollisionWorld::ContactResultCallback {
        double depth = 0.0;
        btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                                 const btCollisionObjectWrapper*, int, int) override {
          depth = std::max(depth, -static_cast<double>(cp.getDistance()));
          return 0;
        }
      } deepest;
      world.contactTest(body.get(), deepest);
      world.removeRigidBody(body.get());
      if (attempt + 1 < kMaxDrops &&
          (deepest.depth > kMaxHullOverlap * kMetre || (deepest.depth > 0 && mesh_penetration(*body) > kMaxMeshPenetration))) {
        ++redrops;
        continue;
      }
      body->setMassProps(0, btVector3(0, 0, 0));
      body->setLinearVelocity(btVector3(0, 0, 0));
      body->setAngularVelocity(btVector3(0, 0, 0));
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world.addRigidBody(body.get());
      btVector3 lo, hi;
      body->getAabb(lo, hi);
      top = std::max(top, hi.z() / kMetre);
      parts.push_back(body.get());
      resting.push_back(to_eigen(body->getWorldTransform()) * body_T_part);
      states.push_back(std::move(state));
      bodies.push_back(std::move(body));
      break;
    }
  }
  core::Pile pile;
  pile.spec = spec;
  pile.redrops = redrops;
  for (auto* b : parts) pile.poses.push_back(to_eigen(b->getWorldTransform()) * body_T_part);
  for (auto& b : bodies) world.removeRigidBody(b.get());
  return pile;
}

void measure_penetration(const core::Mesh& mesh, core::Pile& pile) {
  const collide::SceneCollider scene(mesh, pile.poses, core::GripperSpec{});
  const PenetrationGauge gauge(mesh);
  pile.max_penetration = 0.0;
  pile.touching_pairs = 0;
  for (int i = 0; i < static_cast<int>(pile.poses.size()); ++i)
    for (int j : scene.parts_touching(i)) {
      if (j <= i) continue;
      ++pile.touching_pairs;
      pile.max_penetration = std::max(pile.max_penetration, gauge.depth(scene, pile.poses, i, j));
    }
}

}  // namespace pinch::bin
