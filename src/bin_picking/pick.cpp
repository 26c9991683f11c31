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

}  // namespace

PickResult simulate_pick(const PileModel& model, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                         const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle) {
  return spec.engine == PickEngine::kMujoco
             ? simulate_pick_mujoco(model, pile, part, world_T_gripper, gripper, spec, frame_every, settle)
             : simulate_pick_bullet(model, pile, part, world_T_gripper, gripper, spec, frame_every, settle);
}

PickResult simulate_pick_bullet(const PileModel& model, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                                const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle) {
  const PileModel::Impl& m = *model.impl_;
  PickResult result;
  result.mass = spec.density * m.volume * 1e-9;
  const auto solids = core::open_gripper_solids(gripper);

  std::vector<int> neighbours;
  if (!approach_is_free(m, pile, part, world_T_gripper, gripper, spec, frame_every, settle, result, neighbours)) return result;

  PhysicsWorld physics(m, pile.spec.walls);
  btDiscreteDynamicsWorld& world = physics.world;
  const Eigen::Isometry3d part_T_body(Eigen::Translation3d(m.centre_of_mass));
  btVector3 inertia;
  physics.part_shape->calculateLocalInertia(btScalar(result.mass), inertia);
  // the part and the parts that touch it are dynamic; the rest of the pile lies still as it came to rest, as in the
  // pile's simulation (a whole dynamic pile is one island that costs every hull pair each step)
  std::vector<bool> moves(pile.poses.size(), false);
  moves[part] = true;
  for (int j : neighbours) moves[j] = true;
  std::vector<btRigidBody*> parts;
  for (std::size_t i = 0; i < pile.poses.size(); ++i) {
    const btTransform at = to_bullet(pile.poses[i] * part_T_body);
    const btScalar mass = moves[i] ? btScalar(result.mass) : 0;
    physics.states.emplace_back(new btDefaultMotionState(at));
    btRigidBody::btRigidBodyConstructionInfo info(mass, physics.states.back().get(), physics.part_shape, moves[i] ? inertia : btVector3(0, 0, 0));
    info.m_friction = btScalar(spec.mu);  // against other parts Bullet multiplies the two: μ² between parts
    info.m_restitution = 0.0;
    physics.bodies.emplace_back(new btRigidBody(info));
    parts.push_back(physics.bodies.back().get());
    world.addRigidBody(parts.back());
    // the pile lies still until something touches it: Bullet wakes a sleeping body on contact
    parts.back()->setActivationState(ISLAND_SLEEPING);
  }
  btRigidBody* target = parts[part];
  target->activate(true);

  // the palm is driven (kinematic); each finger is a body on a slider along the pinching direction, pushed by a
  // motor at the closing speed with at most finger_force
  auto box = [](const core::GripperBox& b) {
    auto* s = new btBoxShape(btVector3(b.half_extent.x(), b.half_extent.y(), b.half_extent.z()) * btScalar(kMetre));
    s->initializePolyhedralFeatures();  // face contacts by clipping (the whole pad), as the part's hulls have
    return s;
  };
  // a described hand: the convex hulls of its palm and of each finger's pad link (a linkage's knuckles, which swing
  // out of the way as it closes, are not modelled; its pads slide along x here, not along their path)
  auto solid = [&](int k) -> btCollisionShape* {
    if (!gripper.meshes) return box(solids[k]);
    auto* hull = new btConvexHullShape();
    for (const auto& v : k == 2 ? gripper.meshes->solids[2].vertices : gripper.meshes->pads[k].vertices) {
      const Eigen::Vector3d x = (v - solids[k].centre) * kMetre;
      hull->addPoint(btVector3(btScalar(x.x()), btScalar(x.y()), btScalar(x.z())), false);
    }
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    hull->initializePolyhedralFeatures();
    return hull;
  };
  Eigen::Isometry3d world_T_palm = world_T_gripper * Eigen::Translation3d(solids[2].centre);
  btRigidBody* palm = physics.add_static(solid(2), to_bullet(world_T_palm), 1.0);
  palm->setCollisionFlags(palm->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  palm->setActivationState(DISABLE_DEACTIVATION);
  std::array<btRigidBody*, 2> fingers{};
  std::array<btSliderConstraint*, 2> sliders{};
  for (int f = 0; f < 2; ++f) {
    btCollisionShape* shape = solid(f);
    shape->setMargin(kMargin);
    physics.shapes.emplace_back(shape);
    btVector3 finger_inertia;
    shape->calculateLocalInertia(btScalar(spec.finger_mass), finger_inertia);
    physics.states.emplace_back(new btDefaultMotionState(to_bullet(world_T_gripper * Eigen::Translation3d(solids[f].centre))));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(spec.finger_mass), physics.states.back().get(), shape, finger_inertia);
    info.m_friction = 1.0;  // Bullet multiplies the two: μ against the part while closing
    physics.bodies.emplace_back(new btRigidBody(info));
    fingers[f] = physics.bodies.back().get();
    fingers[f]->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(fingers[f]);
    // the slider's axis is its frames' x: the gripper's pinching direction, in the palm's and the finger's frame
    btTransform in_palm = to_bullet(Eigen::Isometry3d(Eigen::Translation3d(solids[f].centre - solids[2].centre)));
    btTransform in_finger;
    in_finger.setIdentity();
    auto* s = sliders[f] = new btSliderConstraint(*palm, *fingers[f], in_palm, in_finger, true);
    physics.constraints.emplace_back(s);
    const double travel = 0.5 * gripper.max_opening * kMetre, sign = f == 0 ? 1.0 : -1.0;  // finger 1 is at -x
    s->setLowerLinLimit(btScalar(f == 0 ? 0.0 : -travel));
    s->setUpperLinLimit(btScalar(f == 0 ? travel : 0.0));
    s->setLowerAngLimit(0);
    s->setUpperAngLimit(0);
    s->setPoweredLinMotor(true);
    s->setTargetLinMotorVelocity(btScalar(sign * spec.closing_speed * kMetre));
    s->setMaxLinMotorForce(btScalar(spec.finger_force));
    world.addConstraint(s, true);
  }

  double time = 0.0;
  int step_count = 0;
  auto record = [&](bool always) {
    if (frame_every <= 0 || (!always && step_count % frame_every)) return;
    PickFrame frame;
    frame.time = time;
    const Eigen::Isometry3d body_T_part = part_T_body.inverse();
    for (btRigidBody* b : parts) frame.parts.push_back(to_eigen(b->getWorldTransform()) * body_T_part);
    frame.gripper = {to_eigen(fingers[0]->getWorldTransform()), to_eigen(fingers[1]->getWorldTransform()),
                     to_eigen(palm->getWorldTransform())};
    result.frames.push_back(std::move(frame));
  };
  const double touch = 0.5 * kMetre;
  const double linear = kRestSpeed * kMetre, angular = kRestSpeed / 10.0;  // m/s; rad/s about a 10 mm lever
  auto slow = [&](const btRigidBody* b) {
    return b->getLinearVelocity().length() < linear && b->getAngularVelocity().length() < angular;
  };
  // a neighbour at rest that touches neither the part nor a finger is put to sleep, as Bullet would after 2 s (and
  // a body that moves onto it wakes it): most of a pick's cost is neighbours lying still on the pile
  std::vector<int> resting_steps(parts.size(), 0);
  auto sleep_resting_neighbours = [&] {
    for (std::size_t i = 0; i < parts.size(); ++i) {
      btRigidBody* b = parts[i];
      if (!moves[i] || static_cast<int>(i) == part || !b->isActive()) continue;
      resting_steps[i] = slow(b) ? resting_steps[i] + 1 : 0;
      if (resting_steps[i] < kRestSteps) continue;
      resting_steps[i] = 0;
      if (contact_depth(world, b, target) > -touch || contact_depth(world, b, fingers[0]) > -touch ||
          contact_depth(world, b, fingers[1]) > -touch)
        continue;
      b->setActivationState(ISLAND_SLEEPING);
      b->setLinearVelocity(btVector3(0, 0, 0));
      b->setAngularVelocity(btVector3(0, 0, 0));
    }
  };
  auto step = [&] {
    world.stepSimulation(btScalar(spec.time_step), 0);
    time += spec.time_step;
    ++step_count;
    sleep_resting_neighbours();
    record(false);
  };
  auto part_pose = [&](int i) { return to_eigen(parts[i]->getWorldTransform()) * part_T_body.inverse(); };
  auto grip = [&] { return sliders[0]->getLinearPos() - sliders[1]->getLinearPos(); };  // m the fingers closed
  record(true);

  bool gripping = false;
  btGeneric6DofSpring2Constraint* grip_joint_ptr = nullptr;
  // the pick's phases; each failure ends them with its reason
  auto pick_phases = [&] {
    result.grip_width = close_fingers(gripper, spec, time, step, grip);
    record(true);
    const Eigen::Isometry3d palm_T_part_gripped = world_T_palm.inverse() * part_pose(part);
    if (contact_depth(world, fingers[0], target) < -touch || contact_depth(world, fingers[1], target) < -touch) {
      result.outcome = PickOutcome::kMissed;
      return;
    }

    // The grip: Bullet's contacts between stiff fingers and a part squeezed at 40 N creep (a held box slid out at
    // any μ), so the pads' friction is a joint between palm and part at the grip centre whose motors hold the part
    // still against the fingers with at most what Coulomb friction at the two pads gives: 2μF of force and, about
    // the pinching axis, the soft-finger torque 2μF·r (r = 2/3 of the pad's half size). The contacts keep the
    // normal forces. Once the part has slid off the pads the joint lets go.
    const double pad_half = core::pad_contact_radius(gripper);
    const double force = 2.0 * spec.mu * spec.finger_force, torsion = force * (2.0 / 3.0) * pad_half * kMetre;
    const double tilt = 2.0 * spec.finger_force * pad_half * kMetre;  // turning the part against the pads' faces
    const Eigen::Isometry3d palm_T_grip = world_T_palm.inverse() * world_T_gripper;
    const Eigen::Isometry3d body_T_grip = to_eigen(target->getWorldTransform()).inverse() * world_T_gripper;
    auto* joint = new btGeneric6DofSpring2Constraint(*palm, *target, to_bullet(palm_T_grip), to_bullet(body_T_grip));
    physics.constraints.emplace_back(joint);
    btGeneric6DofSpring2Constraint& grip_joint = *joint;
    grip_joint_ptr = joint;
    for (int k = 0; k < 6; ++k) {
      grip_joint.setLimit(k, 1, 0);  // lower above upper: free, only the motors act
      grip_joint.enableMotor(k, true);
      grip_joint.setTargetVelocity(k, 0);
      grip_joint.setMaxMotorForce(k, btScalar(k < 3 ? force : k == 3 ? torsion : tilt));
    }
    world.addConstraint(&grip_joint, true);
    // from now on the pads' friction is the joint's alone, not also the contacts'
    for (btRigidBody* f : fingers) f->setFriction(0);
    for (int i = 0; i < world.getDispatcher()->getNumManifolds(); ++i) {
      btPersistentManifold* mf = world.getDispatcher()->getManifoldByIndexInternal(i);
      if (mf->getBody0() == fingers[0] || mf->getBody0() == fingers[1] || mf->getBody1() == fingers[0] || mf->getBody1() == fingers[1])
        for (int k = 0; k < mf->getNumContacts(); ++k) mf->getContactPoint(k).m_combinedFriction = 0;
    }
    // the fingers now only keep the part between them: squeezed at full force, the stiff contacts' small errors push
    // the part along the pads with a good share of that force, which the joint would have to fight
    for (btSliderConstraint* s : sliders) s->setMaxLinMotorForce(btScalar(std::min(spec.finger_force, kSqueezeWhileHeld)));
    gripping = true;
    auto let_go_if_off_the_pads = [&] {
      if (!gripping) return;
      const Eigen::Isometry3d now = world_T_palm.inverse() * to_eigen(target->getWorldTransform()) * body_T_grip;
      if ((now.translation() - palm_T_grip.translation()).norm() > pad_half) {  // mm
        world.removeConstraint(&grip_joint);
        gripping = false;
      }
    };

    // neighbours lying on the part when the lift starts: their centre higher, touching it
    std::vector<int> on_top;
    for (int i = 0; i < static_cast<int>(parts.size()); ++i)
      if (i != part && contact_depth(world, parts[i], target) > -touch &&
          parts[i]->getWorldTransform().getOrigin().z() > target->getWorldTransform().getOrigin().z())
        on_top.push_back(i);
    std::vector<double> z0;
    for (int i = 0; i < static_cast<int>(parts.size()); ++i) z0.push_back(part_pose(i).translation().z());

    // lift straight up, then hold still. Held means the part never moved against the fingers by more than the
    // tolerances from the grip on (a part that swung round during the lift and then hangs still has turned out of
    // the grasp that was planned: the bar "rotates out"). Once it has, the pick has failed; it runs on
    // kDecideTime to show how (falling out, staying behind), not to the end of the hold
    const int lift_steps = static_cast<int>(std::lround(spec.lift_height / spec.lift_speed / spec.time_step));
    const int hold_steps = static_cast<int>(std::lround(spec.hold_time / spec.time_step));
    const int decide_steps = static_cast<int>(std::lround(kDecideTime / spec.time_step));
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * (spec.lift_height / lift_steps);
    const double palm_z0 = world_T_palm.translation().z();
    // how far the part moved against the fingers: the turn, and the slide of its point at the grasp centre (not of
    // its origin, which a turn about the grasp would swing far)
    const Eigen::Vector3d grip_in_part = palm_T_part_gripped.inverse() * palm_T_grip.translation();
    struct Drift {
      double slip, rotation;
    };
    auto drift = [&] {
      const Eigen::Isometry3d now = world_T_palm.inverse() * part_pose(part);
      return Drift{(now * grip_in_part - palm_T_grip.translation()).norm(),
                   angle_deg(palm_T_part_gripped.linear().transpose() * now.linear())};
    };
    bool broken = false, by_rotation = false;
    for (int k = 0, after = 0; k < lift_steps + hold_steps; ++k) {
      if (k < lift_steps) {
        world_T_palm = Eigen::Translation3d(up) * world_T_palm;
        palm->getMotionState()->setWorldTransform(to_bullet(world_T_palm));
      }
      step();
      let_go_if_off_the_pads();
      if (k + 1 == lift_steps) record(true);
      const Drift d = drift();
      if (!broken && (d.slip > spec.hold_slip || d.rotation > spec.hold_rotation)) {
        broken = true;
        by_rotation = d.rotation > spec.hold_rotation;
      }
      if (broken && ++after >= decide_steps) break;
    }
    record(true);
    const Drift d = drift();
    result.hold_slip = d.slip;
    result.hold_rotation = d.rotation;
    result.lifted = part_pose(part).translation().z() - z0[part];
    // held, and alone: a neighbour that rose with it (more than half the palm's rise) fails the pick either way
    const double palm_rise = world_T_palm.translation().z() - palm_z0;
    for (int i = 0; i < static_cast<int>(parts.size()); ++i)
      if (i != part && part_pose(i).translation().z() - z0[i] > std::max(0.5 * palm_rise, kDraggedRise)) {
        result.outcome = PickOutcome::kDraggedNeighbour;
        result.neighbour_lifted = i;
        return;
      }
    if (!broken) return;  // held: success
    // what broke first: the part turned; or it slid, with a neighbour on it and left behind by the fingers (pinned)
    if (by_rotation) result.outcome = PickOutcome::kRotatedOut;
    else if (!on_top.empty() && result.lifted < 0.5 * palm_rise) result.outcome = PickOutcome::kPinned;
    else result.outcome = PickOutcome::kSlipped;
  };
  pick_phases();
  if (settle) {
    // the gripper lets go (or carries the part away) and the moving parts come to rest where they fall
    if (gripping) world.removeConstraint(grip_joint_ptr);
    for (btSliderConstraint* s : sliders) world.removeConstraint(s);
    for (btRigidBody* f : fingers) world.removeRigidBody(f);
    world.removeRigidBody(palm);
    const bool carried = result.outcome == PickOutcome::kSuccess;
    if (carried) world.removeRigidBody(target);
    // a part held still for the hold has fallen asleep in Bullet's eyes, and would stay in the air
    for (std::size_t i = 0; i < parts.size(); ++i)
      if (moves[i]) parts[i]->activate(true);
    int resting = 0;
    for (double t = 0.0; t < spec.settle_time && resting < kRestSteps; t += spec.time_step) {
      step();
      bool all_resting = true;
      for (std::size_t i = 0; i < parts.size(); ++i)
        if (moves[i] && !(carried && static_cast<int>(i) == part) && !slow(parts[i]))
          all_resting = false;
      resting = all_resting ? resting + 1 : 0;
    }
    record(true);
    for (int i = 0; i < static_cast<int>(parts.size()); ++i) result.after.push_back(part_pose(i));
  }
  return result;
}

}  // namespace pinch::bin_picking
