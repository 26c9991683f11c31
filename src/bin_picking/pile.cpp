// Bullet pile simulation with compound convex-hull shapes built from the skeleton.
#include "pinch/bin_picking/pile.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <optional>
#include <random>

#include "hull_contact.h"
#include "pinch/collide/scene_collider.h"
#include "penetration_gauge.h"
#include "physics_world.h"
#include "pile_model_impl.h"
#include "sphere_directions.h"

namespace pinch::bin_picking {

namespace {
constexpr double kMaxHullOverlap = 1.0;  // mm: deepest overlap of a resting part's hulls with the pile's or the ground
// mm: deepest true-mesh interpenetration of a resting part with the pile. The hulls are reduced to 32 support
// points, which cut the corners of round parts (a bolt's head) by more than kMaxHullOverlap.
constexpr double kMaxMeshPenetration = 1.4;
constexpr int kMaxDrops = 8;             // tries per part before a deeper overlap is accepted
constexpr int kHullDirections = 32;      // support directions that define each convex piece's reduced hull
constexpr double kStep = 1.0 / 120.0;    // s: Bullet time step (1/240 cost 2.6x the time for the same piles)
constexpr int kCalmSteps = 12;           // steps (0.1 s) a new part must stay slow before it is frozen

}  // namespace


PileModel::PileModel(const core::Mesh& solid, const core::Skeleton& skeleton, const Eigen::Vector3d& com)
    : impl_(std::make_unique<Impl>(solid, com)) {
  impl_->part_radius = core::bounds(solid).diagonal() / 2;
  double volume6 = 0.0;
  for (const auto& t : solid.triangles) volume6 += solid.vertices[t[0]].dot(solid.vertices[t[1]].cross(solid.vertices[t[2]]));
  impl_->volume = std::abs(volume6) / 6.0;
  for (const auto& piece : skeleton_convex_pieces(solid, skeleton)) {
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
    for (const Eigen::Vector3d& d : sphere_directions(kHullDirections)) {
      const btVector3 v = full.localGetSupportingVertexWithoutMargin(btVector3(d.x(), d.y(), d.z()));
      for (int c = 0; c < 3; ++c) support.push_back(v[c]);
    }
    btConvexHullComputer reduced;
    reduced.compute(support.data(), 3 * sizeof(double), kHullDirections, 0, 0);
    impl_->hulls.emplace_back(&reduced.vertices[0], &reduced.vertices[0] + reduced.vertices.size());
  }
}

PileModel::~PileModel() = default;

core::Pile simulate_pile(const core::Mesh& mesh, const core::Skeleton& skeleton, const Eigen::Vector3d& com,
                         const core::PileSpec& spec) {
  return simulate_pile(PileModel(mesh, skeleton, com), spec);
}

namespace {
// The pile made one drop at a time: each new part falls from a random pose onto the parts at rest, settles, and
// is frozen (static) there. Left dynamic, the whole pile is one Bullet island that never sleeps while a part is
// moving, and each step costs every contact in the pile.
class Dropper {
 public:
  Dropper(const PileModel::Impl& m, const core::PileSpec& spec, bool measure)
      : m_(m), spec_(spec), measure_(measure), physics_(m, spec.walls), rng_(spec.seed), body_T_part_(Eigen::Translation3d(-m.centre_of_mass)) {
    physics_.part_shape->calculateLocalInertia(kMass, inertia_);
  }

  core::Pile pile() {
    for (int i = 0; i < spec_.count; ++i)
      for (int attempt = 0;; ++attempt) {
        auto state = std::make_unique<btDefaultMotionState>(drop_pose());
        std::unique_ptr<btRigidBody> body = falling_body(state.get());
        physics_.world.addRigidBody(body.get());
        settle(*body);
        depths_.reset();
        const bool redrop = attempt + 1 < kMaxDrops && too_deep(*body);
        physics_.world.removeRigidBody(body.get());
        if (redrop) {
          ++redrops_;
          continue;
        }
        if (measure_) measure(*body);
        freeze(std::move(state), std::move(body));
        break;
      }
    core::Pile pile;
    pile.spec = spec_;
    pile.redrops = redrops_;
    pile.poses = resting_;
    pile.max_penetration = max_penetration_;
    pile.touching_pairs = touching_pairs_;
    return pile;
  }

 private:
  static constexpr btScalar kMass = 0.3;  // kg; only ratios matter here

  btTransform drop_pose() {
    const double r = spec_.drop_radius * std::sqrt(uni_(rng_)), a = 2 * M_PI * uni_(rng_);
    // one draw per declarator, in the order gcc evaluated the constructor's arguments (right to left): any compiler
    // then makes the same piles
    const double qz = gauss_(rng_), qy = gauss_(rng_), qx = gauss_(rng_), qw = gauss_(rng_);
    const Eigen::Quaterniond q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    btTransform at;
    at.setOrigin(btVector3(r * std::cos(a), r * std::sin(a), top_ + spec_.drop_clearance + m_.part_radius) * kMetre);
    at.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
    return at;
  }
  std::unique_ptr<btRigidBody> falling_body(btDefaultMotionState* state) const {
    btRigidBody::btRigidBodyConstructionInfo info(kMass, state, physics_.part_shape, inertia_);
    info.m_friction = 0.5;
    info.m_restitution = 0.1;
    info.m_linearDamping = 0.1;
    info.m_angularDamping = 0.3;
    return std::make_unique<btRigidBody>(info);
  }
  // slower than 20 mm/s and 0.5 rad/s for kCalmSteps steps, or 3 s of simulated time
  void settle(const btRigidBody& body) {
    int calm = 0;
    for (int step = 0; step < 360 && calm < kCalmSteps; ++step) {
      physics_.world.stepSimulation(kStep, 0);
      const bool still = body.getLinearVelocity().length() < 0.02 && body.getAngularVelocity().length() < 0.5;
      calm = still ? calm + 1 : 0;
    }
  }
  // Bullet sometimes lets a falling part wedge deep into another's hulls and rest there. Such a drop is thrown away
  // and made again from the next random pose, so that resting hulls overlap by at most kMaxHullOverlap and true
  // meshes by at most kMaxMeshPenetration; after kMaxDrops tries the last one is kept (the true-mesh depth is
  // reported either way). Must run before the body leaves the world.
  bool too_deep(btRigidBody& body) {
    struct Deepest : btCollisionWorld::ContactResultCallback {
      double depth = 0.0;
      btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                               const btCollisionObjectWrapper*, int, int) override {
        depth = std::max(depth, -static_cast<double>(cp.getDistance()));
        return 0;
      }
    } deepest;
    physics_.world.contactTest(&body, deepest);
    return deepest.depth > kMaxHullOverlap * kMetre || (deepest.depth > 0 && mesh_penetration(body) > kMaxMeshPenetration);
  }
  // the new part's true-mesh interpenetration with each resting one it touches, mm; kept for measure()
  double mesh_penetration(const btRigidBody& body) {
    std::vector<Eigen::Isometry3d> poses = resting_;
    poses.push_back(to_eigen(body.getWorldTransform()) * body_T_part_);
    const collide::SceneCollider scene(m_.part, poses, core::GripperSpec{});
    const int n = static_cast<int>(resting_.size());
    depths_.emplace();
    double d = 0.0;
    for (int j : scene.parts_touching(n)) d = std::max(d, depths_->emplace_back(m_.gauge.depth(scene, poses, j, n)));
    return d;
  }
  // the resting part's pairs with those below it, as measure_penetration counts them afterwards: the drop test's
  // depths when it took them, else taken now
  void measure(const btRigidBody& body) {
    if (!depths_) mesh_penetration(body);
    touching_pairs_ += static_cast<int>(depths_->size());
    for (double d : *depths_) max_penetration_ = std::max(max_penetration_, d);
  }
  void freeze(std::unique_ptr<btDefaultMotionState> state, std::unique_ptr<btRigidBody> body) {
    body->setMassProps(0, btVector3(0, 0, 0));
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    physics_.world.addRigidBody(body.get());
    btVector3 lo, hi;
    body->getAabb(lo, hi);
    top_ = std::max(top_, hi.z() / kMetre);
    resting_.push_back(to_eigen(body->getWorldTransform()) * body_T_part_);
    physics_.states.push_back(std::move(state));
    physics_.bodies.push_back(std::move(body));
  }

  const PileModel::Impl& m_;
  const core::PileSpec& spec_;
  const bool measure_;
  PhysicsWorld physics_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uni_{0.0, 1.0};
  std::normal_distribution<double> gauss_{0.0, 1.0};
  const Eigen::Isometry3d body_T_part_;
  btVector3 inertia_;
  double top_ = 0.0;
  int redrops_ = 0;
  std::vector<Eigen::Isometry3d> resting_;  // world_T_part of the parts frozen so far
  std::optional<std::vector<double>> depths_;  // this drop's true-mesh depths against the parts it touches
  double max_penetration_ = 0.0;
  int touching_pairs_ = 0;
};
}  // namespace

core::Pile simulate_pile(const PileModel& model, const core::PileSpec& spec, bool measure) {
  return Dropper(*model.impl_, spec, measure).pile();
}

namespace {
void measure_in(const collide::SceneCollider& scene, const PenetrationGauge& gauge, core::Pile& pile) {
  pile.max_penetration = 0.0;
  pile.touching_pairs = 0;
  for (int i = 0; i < static_cast<int>(pile.poses.size()); ++i)
    for (int j : scene.parts_touching(i)) {
      if (j <= i) continue;
      ++pile.touching_pairs;
      pile.max_penetration = std::max(pile.max_penetration, gauge.depth(scene, pile.poses, i, j));
    }
}
}  // namespace

void measure_penetration(const core::Mesh& mesh, core::Pile& pile) {
  const collide::SceneCollider scene(mesh, pile.poses, core::GripperSpec{});
  measure_in(scene, PenetrationGauge(mesh), pile);
}

void measure_penetration(const PileModel& model, core::Pile& pile) {
  measure_in(collide::SceneCollider(model.impl_->part, pile.poses, core::GripperSpec{}), model.impl_->gauge, pile);
}

const collide::PartModel& PileModel::part_model() const { return impl_->part; }

PartPileModels::PartPileModels(const geom::Part& part, const core::Skeleton& skeleton)
    : model(part.solid(), skeleton, part.report.centre_of_mass),
      own_surface_(&part.solid() != &part.mesh ? std::make_unique<collide::PartModel>(part.mesh) : nullptr) {}

}  // namespace pinch::bin_picking
