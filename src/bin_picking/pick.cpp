// Simulated picks in Bullet (pick.h): approach checked against the pile, fingers closed by force-limited motors,
// lift and hold by a driven palm, the pile dynamic around the part.
#include "pinch/bin_picking/pick.h"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>

#include <algorithm>
#include <cmath>

#include "physics_world.h"
#include "pick_common.h"
#include "pinch/collide/scene_collider.h"

namespace pinch::bin_picking {

namespace {

constexpr double kSqueezeWhileHeld = 10.0;  // N: the most each finger pushes once the grip joint holds the part
constexpr double kStickReturn = 50.0;  // mm/s (over the pad radius, rad/s) the grip pulls a crept part back to where it stuck

// the deepest contact (m, positive inside) between two bodies in the world's current manifolds, or a negative gap
double contact_depth(btCollisionWorld& world, const btCollisionObject* a, const btCollisionObject* b) {
  double deepest = -1.0;
  btDispatcher* d = world.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    if (!((m->getBody0() == a && m->getBody1() == b) || (m->getBody0() == b && m->getBody1() == a))) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) deepest = std::max(deepest, -double(m->getContactPoint(k).getDistance()));
  }
  return deepest;
}


// Bullet's steps per spec step: enough that the grip force F moves the part (mass m) by at most kMostStepTravel in
// one of them (F dt² / m), at most kMostSubsteps.
int bullet_substeps(const PickSpec& spec, double mass) {
  const double stable = std::sqrt(kMostStepTravel * kMetre * mass / std::max(spec.finger_force, 1e-9));  // s
  return std::clamp(static_cast<int>(std::ceil(spec.time_step / stable - 1e-9)), 1, kMostSubsteps);
}

// One Bullet pick after a free approach, in the phases simulate_pick_bullet runs: bodies (the part, the parts
// that touch it, the still pile), the gripper (a driven palm and two motor-driven fingers), close, grip, lift and
// hold, judge, settle. Each phase reads and writes the pick's state below; the order of Bullet calls is the pick.
class BulletPick {
 public:
  BulletPick(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
             const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, PickResult& result)
      : m_(m), pile_(pile), part_(part), world_T_gripper_(world_T_gripper), gripper_(gripper), spec_(spec),
        frame_every_(frame_every), result_(result), solids_(core::open_gripper_solids(gripper)), physics_(m, pile.spec.walls),
        world_(physics_.world), part_T_body_(Eigen::Translation3d(m.centre_of_mass)) {}

  void add_bodies(const std::vector<int>& neighbours);
  void add_gripper();
  bool close();
  void grip();
  void lift_hold_and_judge();
  void settle();

 private:
  btCollisionShape* solid(int k) const;
  void record(bool always);
  bool slow(const btRigidBody* b) const {
    return b->getLinearVelocity().length() < kLinearRest && b->getAngularVelocity().length() < kAngularRest;
  }
  void sleep_resting_neighbours();
  void step(const Eigen::Vector3d& palm_move = Eigen::Vector3d::Zero());
  void couple_fingers();
  Eigen::Isometry3d part_pose(int i) const { return to_eigen(parts_[i]->getWorldTransform()) * part_T_body_.inverse(); }
  double grip_width() const { return sliders_[0]->getLinearPos() - sliders_[1]->getLinearPos(); }  // m the fingers closed
  void let_go_if_off_the_pads();

  static constexpr double kCoupling = 50.0;  // 1/s: speed correction per metre out of symmetry (1 mm at 50 mm/s)
  static constexpr double kTouch = 0.5 * kMetre;                                   // m: a contact this deep touches
  static constexpr double kLinearRest = kRestSpeed * kMetre, kAngularRest = kRestSpeed / 10.0;  // m/s; rad/s about 10 mm

  const PileModel::Impl& m_;
  const core::Pile& pile_;
  const int part_;
  const Eigen::Isometry3d world_T_gripper_;
  const core::GripperSpec& gripper_;
  const PickSpec& spec_;
  const int frame_every_;
  PickResult& result_;
  const std::array<core::GripperBox, 3> solids_;
  PhysicsWorld physics_;
  btDiscreteDynamicsWorld& world_;
  const Eigen::Isometry3d part_T_body_;
  std::vector<bool> moves_;          // the part and the parts that touch it are dynamic
  std::vector<btRigidBody*> parts_;
  btRigidBody* target_ = nullptr;
  btRigidBody* palm_ = nullptr;
  Eigen::Isometry3d world_T_palm_;
  std::array<btRigidBody*, 2> fingers_{};
  std::array<btSliderConstraint*, 2> sliders_{};
  double time_ = 0.0;
  int step_count_ = 0;
  const int substeps_ = bullet_substeps(spec_, result_.mass);
  std::vector<int> resting_steps_;
  // the grip
  btGeneric6DofSpring2Constraint* grip_joint_ = nullptr;
  bool gripping_ = false;
  double pad_half_ = 0.0;
  Eigen::Isometry3d palm_T_part_gripped_, palm_T_grip_, body_T_grip_;
};

void BulletPick::add_bodies(const std::vector<int>& neighbours) {
  btVector3 inertia;
  physics_.part_shape->calculateLocalInertia(btScalar(result_.mass), inertia);
  // the rest of the pile lies still as it came to rest, as in the pile's simulation (a whole dynamic pile is one
  // island that costs every hull pair each step)
  moves_.assign(pile_.poses.size(), false);
  moves_[part_] = true;
  for (int j : neighbours) moves_[j] = true;
  for (std::size_t i = 0; i < pile_.poses.size(); ++i) {
    const btTransform at = to_bullet(pile_.poses[i] * part_T_body_);
    const btScalar mass = moves_[i] ? btScalar(result_.mass) : 0;
    physics_.states.emplace_back(new btDefaultMotionState(at));
    btRigidBody::btRigidBodyConstructionInfo info(mass, physics_.states.back().get(), physics_.part_shape, moves_[i] ? inertia : btVector3(0, 0, 0));
    info.m_friction = btScalar(spec_.mu);  // against other parts Bullet multiplies the two: μ² between parts
    info.m_restitution = 0.0;
    physics_.bodies.emplace_back(new btRigidBody(info));
    parts_.push_back(physics_.bodies.back().get());
    world_.addRigidBody(parts_.back());
    // the pile lies still until something touches it: Bullet wakes a sleeping body on contact
    parts_.back()->setActivationState(ISLAND_SLEEPING);
  }
  target_ = parts_[part_];
  target_->activate(true);
  resting_steps_.assign(parts_.size(), 0);
}

// A box gripper's solid k, or for a described hand the convex hull of its palm (k = 2) or of finger k's pad link
// (a linkage's knuckles, which swing out of the way as it closes, are not modelled; its pads slide along x here,
// not along their path)
btCollisionShape* BulletPick::solid(int k) const {
  // the box gripper's solids are hulls too, of their corners: a box against the part's hulls went through Bullet's
  // own convex test (box against hull), which let a finger sink about 5 mm into a hull (a 22 mm section gripped at 12 mm), while
  // hull against hull goes through hull_contact's separating axes
  std::vector<Eigen::Vector3d> corners;
  const core::GripperBox& b = solids_[k];
  for (int c = 0; !gripper_.meshes && c < 8; ++c)
    corners.push_back(b.centre + Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1).cwiseProduct(b.half_extent));
  auto* hull = new btConvexHullShape();
  for (const auto& v : gripper_.meshes ? (k == 2 ? gripper_.meshes->solids[2].vertices : gripper_.meshes->pads[k].vertices) : corners) {
    const Eigen::Vector3d x = (v - b.centre) * kMetre;
    hull->addPoint(btVector3(btScalar(x.x()), btScalar(x.y()), btScalar(x.z())), false);
  }
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  hull->initializePolyhedralFeatures();
  return hull;
}

// The palm is driven (kinematic); each finger is a body on a slider along the pinching direction, pushed by a
// motor at the closing speed with at most finger_force.
void BulletPick::add_gripper() {
  world_T_palm_ = world_T_gripper_ * Eigen::Translation3d(solids_[2].centre);
  palm_ = physics_.add_static(solid(2), to_bullet(world_T_palm_), 1.0);
  palm_->setCollisionFlags(palm_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  palm_->setActivationState(DISABLE_DEACTIVATION);
  for (int f = 0; f < 2; ++f) {
    btCollisionShape* shape = solid(f);
    shape->setMargin(kMargin);
    physics_.shapes.emplace_back(shape);
    btVector3 finger_inertia;
    shape->calculateLocalInertia(btScalar(spec_.finger_mass), finger_inertia);
    physics_.states.emplace_back(new btDefaultMotionState(to_bullet(world_T_gripper_ * Eigen::Translation3d(solids_[f].centre))));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(spec_.finger_mass), physics_.states.back().get(), shape, finger_inertia);
    info.m_friction = 1.0;  // Bullet multiplies the two: μ against the part while closing
    physics_.bodies.emplace_back(new btRigidBody(info));
    fingers_[f] = physics_.bodies.back().get();
    fingers_[f]->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(fingers_[f]);
    // the slider's axis is its frames' x: the gripper's pinching direction, in the palm's and the finger's frame
    btTransform in_palm = to_bullet(Eigen::Isometry3d(Eigen::Translation3d(solids_[f].centre - solids_[2].centre)));
    btTransform in_finger;
    in_finger.setIdentity();
    auto* s = sliders_[f] = new btSliderConstraint(*palm_, *fingers_[f], in_palm, in_finger, true);
    physics_.constraints.emplace_back(s);
    const double travel = 0.5 * gripper_.max_opening * kMetre, sign = f == 0 ? 1.0 : -1.0;  // finger 1 is at -x
    s->setLowerLinLimit(btScalar(f == 0 ? 0.0 : -travel));
    s->setUpperLinLimit(btScalar(f == 0 ? travel : 0.0));
    s->setLowerAngLimit(0);
    s->setUpperAngLimit(0);
    s->setPoweredLinMotor(true);
    s->setTargetLinMotorVelocity(btScalar(sign * spec_.closing_speed * kMetre));
    s->setMaxLinMotorForce(btScalar(spec_.finger_force));
    world_.addConstraint(s, true);
  }
  record(true);
}

void BulletPick::record(bool always) {
  if (frame_every_ <= 0 || (!always && step_count_ % frame_every_)) return;
  PickFrame frame;
  frame.time = time_;
  const Eigen::Isometry3d body_T_part = part_T_body_.inverse();
  for (btRigidBody* b : parts_) frame.parts.push_back(to_eigen(b->getWorldTransform()) * body_T_part);
  frame.gripper = {to_eigen(fingers_[0]->getWorldTransform()), to_eigen(fingers_[1]->getWorldTransform()),
                   to_eigen(palm_->getWorldTransform())};
  result_.frames.push_back(std::move(frame));
}

// A neighbour at rest that touches neither the part nor a finger is put to sleep, as Bullet would after 2 s (and a
// body that moves onto it wakes it): most of a pick's cost is neighbours lying still on the pile.
void BulletPick::sleep_resting_neighbours() {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    btRigidBody* b = parts_[i];
    if (!moves_[i] || static_cast<int>(i) == part_ || !b->isActive()) continue;
    resting_steps_[i] = slow(b) ? resting_steps_[i] + 1 : 0;
    if (resting_steps_[i] < kRestSteps) continue;
    resting_steps_[i] = 0;
    if (contact_depth(world_, b, target_) > -kTouch || contact_depth(world_, b, fingers_[0]) > -kTouch ||
        contact_depth(world_, b, fingers_[1]) > -kTouch)
      continue;
    b->setActivationState(ISLAND_SLEEPING);
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->setAngularVelocity(btVector3(0, 0, 0));
  }
}

// The two fingers are coupled, as a parallel gripper's rack and pinion couples them (and as the MuJoCo pick's are):
// each drive's speed is corrected by how far the fingers are from symmetric about the palm, so a finger that a
// neighbour stops holds the other back instead of letting it push the part across to it.
void BulletPick::couple_fingers() {
  if (!sliders_[0]) return;
  const double asymmetry = sliders_[0]->getLinearPos() + sliders_[1]->getLinearPos();  // m: finger 1 closes to -x
  const double v = spec_.closing_speed * kMetre;
  sliders_[0]->setTargetLinMotorVelocity(btScalar(v - kCoupling * asymmetry));
  sliders_[1]->setTargetLinMotorVelocity(btScalar(-v - kCoupling * asymmetry));
}

// One of the spec's steps, in substeps_ of Bullet's; the driven palm moves by `palm_move` (mm, world) over it, a
// substep's share at each.
void BulletPick::step(const Eigen::Vector3d& palm_move) {
  for (int k = 0; k < substeps_; ++k) {
    if (!palm_move.isZero()) {
      world_T_palm_ = Eigen::Translation3d(palm_move / substeps_) * world_T_palm_;
      palm_->getMotionState()->setWorldTransform(to_bullet(world_T_palm_));
    }
    couple_fingers();
    world_.stepSimulation(btScalar(spec_.time_step / substeps_), 0);
  }
  time_ += spec_.time_step;
  ++step_count_;
  sleep_resting_neighbours();
  record(false);
}

// The fingers close until they stall; false (a miss) when either is not touching the part then.
bool BulletPick::close() {
  result_.grip_width = close_fingers(gripper_, spec_, time_, [this] { step(); }, [this] { return grip_width(); });
  record(true);
  palm_T_part_gripped_ = world_T_palm_.inverse() * part_pose(part_);
  if (contact_depth(world_, fingers_[0], target_) < -kTouch || contact_depth(world_, fingers_[1], target_) < -kTouch) {
    result_.outcome = PickOutcome::kMissed;
    return false;
  }
  return true;
}

// The grip: Bullet's contacts between stiff fingers and a part squeezed at 40 N creep (a held box slid out at any
// μ), so the pads' friction is a joint between palm and part at the grip centre whose motors hold the part still
// against the fingers with at most what Coulomb friction at the two pads gives: 2μF of force and, about the
// pinching axis, the soft-finger torque 2μF·r (r = 2/3 of the pad's half size). The contacts keep the normal
// forces. Once the part has slid off the pads the joint lets go.
void BulletPick::grip() {
  pad_half_ = core::pad_contact_radius(gripper_);
  const double force = 2.0 * spec_.mu * spec_.finger_force, torsion = force * (2.0 / 3.0) * pad_half_ * kMetre;
  const double tilt = 2.0 * spec_.finger_force * pad_half_ * kMetre;  // turning the part against the pads' faces
  palm_T_grip_ = world_T_palm_.inverse() * world_T_gripper_;
  body_T_grip_ = to_eigen(target_->getWorldTransform()).inverse() * world_T_gripper_;
  grip_joint_ = new btGeneric6DofSpring2Constraint(*palm_, *target_, to_bullet(palm_T_grip_), to_bullet(body_T_grip_));
  physics_.constraints.emplace_back(grip_joint_);
  for (int k = 0; k < 6; ++k) {
    grip_joint_->setLimit(k, 1, 0);  // lower above upper: free, only the motors act
    grip_joint_->enableMotor(k, true);
    // a servo to the pose the part was gripped in, not a bare velocity motor: static friction sticks, and a motor
    // that only stops velocity lets the solver's small errors add up to a steady creep under a constant load
    grip_joint_->setServo(k, true);
    grip_joint_->setServoTarget(k, 0);
    grip_joint_->setTargetVelocity(k, btScalar(k < 3 ? kStickReturn * kMetre : kStickReturn / pad_half_));
    grip_joint_->setMaxMotorForce(k, btScalar(k < 3 ? force : k == 3 ? torsion : tilt));
  }
  world_.addConstraint(grip_joint_, true);
  // from now on the pads' friction is the joint's alone, not also the contacts'
  for (btRigidBody* f : fingers_) f->setFriction(0);
  for (int i = 0; i < world_.getDispatcher()->getNumManifolds(); ++i) {
    btPersistentManifold* mf = world_.getDispatcher()->getManifoldByIndexInternal(i);
    if (mf->getBody0() == fingers_[0] || mf->getBody0() == fingers_[1] || mf->getBody1() == fingers_[0] || mf->getBody1() == fingers_[1])
      for (int k = 0; k < mf->getNumContacts(); ++k) mf->getContactPoint(k).m_combinedFriction = 0;
  }
  // the fingers now only keep the part between them: squeezed at full force, the stiff contacts' small errors push
  // the part along the pads with a good share of that force, which the joint would have to fight
  for (btSliderConstraint* s : sliders_) s->setMaxLinMotorForce(btScalar(std::min(spec_.finger_force, kSqueezeWhileHeld)));
  gripping_ = true;
}

void BulletPick::let_go_if_off_the_pads() {
  if (!gripping_) return;
  const Eigen::Isometry3d now = world_T_palm_.inverse() * to_eigen(target_->getWorldTransform()) * body_T_grip_;
  if ((now.translation() - palm_T_grip_.translation()).norm() > pad_half_) {  // mm
    world_.removeConstraint(grip_joint_);
    gripping_ = false;
  }
}

// Lift straight up, then hold still. Held means the part never moved against the fingers by more than the
// tolerances from the grip on (a part that swung round during the lift and then hangs still has turned out of the
// grasp that was planned: "rotates out"). Once it has, the pick has failed; it runs on kDecideTime to show how
// (falling out, staying behind), not to the end of the hold. Then the outcome: dragged, rotated out, pinned,
// slipped or held.
void BulletPick::lift_hold_and_judge() {
  // neighbours lying on the part when the lift starts: their centre higher, touching it
  std::vector<int> on_top;
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i)
    if (i != part_ && contact_depth(world_, parts_[i], target_) > -kTouch &&
        parts_[i]->getWorldTransform().getOrigin().z() > target_->getWorldTransform().getOrigin().z())
      on_top.push_back(i);
  std::vector<double> z0;
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i) z0.push_back(part_pose(i).translation().z());

  const int lift_steps = static_cast<int>(std::lround(spec_.lift_height / spec_.lift_speed / spec_.time_step));
  const int hold_steps = static_cast<int>(std::lround(spec_.hold_time / spec_.time_step));
  const int decide_steps = static_cast<int>(std::lround(kDecideTime / spec_.time_step));
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * (spec_.lift_height / lift_steps);
  const double palm_z0 = world_T_palm_.translation().z();
  // how far the part moved against the fingers: the turn, and the slide of its point at the grasp centre (not of
  // its origin, which a turn about the grasp would swing far)
  const Eigen::Vector3d grip_in_part = palm_T_part_gripped_.inverse() * palm_T_grip_.translation();
  struct Drift {
    double slip, rotation;
  };
  auto drift = [&] {
    const Eigen::Isometry3d now = world_T_palm_.inverse() * part_pose(part_);
    return Drift{(now * grip_in_part - palm_T_grip_.translation()).norm(),
                 angle_deg(palm_T_part_gripped_.linear().transpose() * now.linear())};
  };
  bool broken = false, by_rotation = false;
  for (int k = 0, after = 0; k < lift_steps + hold_steps; ++k) {
    step(k < lift_steps ? up : Eigen::Vector3d::Zero());
    let_go_if_off_the_pads();
    if (k + 1 == lift_steps) record(true);
    const Drift d = drift();
    if (!broken && (d.slip > spec_.hold_slip || d.rotation > spec_.hold_rotation)) {
      broken = true;
      by_rotation = d.rotation > spec_.hold_rotation;
    }
    if (broken && ++after >= decide_steps) break;
  }
  record(true);
  const Drift d = drift();
  result_.hold_slip = d.slip;
  result_.hold_rotation = d.rotation;
  result_.lifted = part_pose(part_).translation().z() - z0[part_];
  // held, and alone: a neighbour that rose with it (more than half the palm's rise) fails the pick either way
  const double palm_rise = world_T_palm_.translation().z() - palm_z0;
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i)
    if (i != part_ && part_pose(i).translation().z() - z0[i] > std::max(0.5 * palm_rise, kDraggedRise)) {
      result_.outcome = PickOutcome::kDraggedNeighbour;
      result_.neighbour_lifted = i;
      return;
    }
  if (!broken) return;  // held: success
  // what broke first: the part turned; or it slid, with a neighbour on it and left behind by the fingers (pinned)
  if (by_rotation) result_.outcome = PickOutcome::kRotatedOut;
  else if (!on_top.empty() && result_.lifted < 0.5 * palm_rise) result_.outcome = PickOutcome::kPinned;
  else result_.outcome = PickOutcome::kSlipped;
}

// The gripper lets go (or carries the part away) and the moving parts come to rest where they fall.
void BulletPick::settle() {
  if (gripping_) world_.removeConstraint(grip_joint_);
  for (btSliderConstraint* s : sliders_) world_.removeConstraint(s);
  sliders_ = {};
  for (btRigidBody* f : fingers_) world_.removeRigidBody(f);
  world_.removeRigidBody(palm_);
  const bool carried = result_.outcome == PickOutcome::kSuccess;
  if (carried) world_.removeRigidBody(target_);
  // a part held still for the hold has fallen asleep in Bullet's eyes, and would stay in the air
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (moves_[i]) parts_[i]->activate(true);
  int resting = 0;
  for (double t = 0.0; t < spec_.settle_time && resting < kRestSteps; t += spec_.time_step) {
    step();
    bool all_resting = true;
    for (std::size_t i = 0; i < parts_.size(); ++i)
      if (moves_[i] && !(carried && static_cast<int>(i) == part_) && !slow(parts_[i])) all_resting = false;
    resting = all_resting ? resting + 1 : 0;
  }
  record(true);
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i) result_.after.push_back(part_pose(i));
}

}  // namespace

PickResult pick_in_bullet(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                          const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                          const std::vector<int>& neighbours, PickResult result) {
  BulletPick pick(m, pile, part, world_T_gripper, gripper, spec, frame_every, result);
  pick.add_bodies(neighbours);
  pick.add_gripper();
  if (pick.close()) {
    pick.grip();
    pick.lift_hold_and_judge();
  }
  if (settle) pick.settle();
  return result;
}

PickResult simulate_pick(const PileModel& model, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                         const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle) {
  const PileModel::Impl& m = *model.impl_;
  PickResult result;
  result.mass = spec.density * m.volume * 1e-9;
  std::vector<int> neighbours;
  if (!approach_is_free(m, pile, part, world_T_gripper, gripper, spec, frame_every, settle, result, neighbours)) return result;
  return spec.engine == PickEngine::kMujoco
             ? pick_in_mujoco(m, pile, part, world_T_gripper, gripper, spec, frame_every, settle, neighbours, std::move(result))
             : pick_in_bullet(m, pile, part, world_T_gripper, gripper, spec, frame_every, settle, neighbours, std::move(result));
}

}  // namespace pinch::bin_picking
