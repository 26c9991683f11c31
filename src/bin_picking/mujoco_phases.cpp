// The MuJoCo pick's closing, lift, hold and settling, with the Bullet pick's tolerances and reasons (mujoco_scene.h).
#include <cmath>

#include "mujoco_scene.h"

namespace pinch::bin_picking {

namespace {

constexpr double kM = 1e-3;

Eigen::Isometry3d body_pose(const mjData& d, int body) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(d.xpos[3 * body], d.xpos[3 * body + 1], d.xpos[3 * body + 2]) / kM;
  T.linear() = Eigen::Quaterniond(d.xquat[4 * body], d.xquat[4 * body + 1], d.xquat[4 * body + 2], d.xquat[4 * body + 3])
                   .normalized().toRotationMatrix();
  return T;
}

// the deepest contact (m, positive inside) between two bodies now, or a negative gap
double contact_depth(const mjModel& mm, const mjData& d, int body_a, int body_b) {
  double deepest = -1.0;
  for (int i = 0; i < d.ncon; ++i) {
    const int a = mm.geom_bodyid[d.contact[i].geom1], b = mm.geom_bodyid[d.contact[i].geom2];
    if ((a == body_a && b == body_b) || (a == body_b && b == body_a)) deepest = std::max(deepest, -double(d.contact[i].dist));
  }
  return deepest;
}

void set_collisions(mjModel& mm, int body, bool on) {
  for (int g = 0; g < mm.ngeom; ++g)
    if (mm.geom_bodyid[g] == body) mm.geom_contype[g] = mm.geom_conaffinity[g] = on ? 1 : 0;
}

}  // namespace

PickResult run_mujoco_phases(mjModel& mm, mjData& d, const PileModel::Impl& m, const core::Pile& pile, int part,
                             const std::vector<bool>& moves, const Eigen::Isometry3d& world_T_gripper,
                             const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                             PickResult result) {
  const int n = static_cast<int>(pile.poses.size());
  std::vector<int> body(n, -1);
  for (int i = 0; i < n; ++i)
    if (moves[i]) body[i] = mj_name2id(&mm, mjOBJ_BODY, ("p" + std::to_string(i)).c_str());
  const int palm = mj_name2id(&mm, mjOBJ_BODY, "palm");
  const int fingers[2] = {mj_name2id(&mm, mjOBJ_BODY, "finger0"), mj_name2id(&mm, mjOBJ_BODY, "finger1")};
  const int slide[2] = {mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "slide0")],
                        mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "slide1")]};
  const Eigen::Isometry3d part_T_body(Eigen::Translation3d(m.centre_of_mass));
  auto part_pose = [&](int i) { return body[i] < 0 ? pile.poses[i] : Eigen::Isometry3d(body_pose(d, body[i]) * part_T_body.inverse()); };
  double time = 0.0;
  int step_count = 0;
  auto record = [&](bool always) {
    if (frame_every <= 0 || (!always && step_count % frame_every)) return;
    PickFrame frame;
    frame.time = time;
    for (int i = 0; i < n; ++i) frame.parts.push_back(part_pose(i));
    frame.gripper = {body_pose(d, fingers[0]), body_pose(d, fingers[1]), body_pose(d, palm)};
    result.frames.push_back(std::move(frame));
  };
  auto step = [&] {
    mj_step(&mm, &d);
    time += spec.time_step;
    ++step_count;
    record(false);
  };
  // the fingers' targets close at the closing speed (finger 1, at -x, closes along +x), on past the middle by as much
  // as the servo needs to press with F there
  const double kp = mm.actuator_gainprm[0];
  const double travel = 0.5 * gripper.max_opening * kM + 2.0 * spec.finger_force / kp;
  const double closing = spec.closing_speed * kM * spec.time_step;
  auto close_targets = [&] {
    d.ctrl[0] = std::min(travel, d.ctrl[0] + closing);
    d.ctrl[1] = std::max(-travel, d.ctrl[1] - closing);
  };
  mj_forward(&mm, &d);
  record(true);
  auto grip = [&] { return d.qpos[slide[0]] - d.qpos[slide[1]]; };  // m the fingers closed
  const double touch = 0.5 * kM;
  bool carried = false;
  Eigen::Isometry3d held_at = Eigen::Isometry3d::Identity();
  auto phases = [&] {
    result.grip_width = close_fingers(gripper, spec, time, [&] { close_targets(); step(); }, grip);
    record(true);
    const Eigen::Isometry3d palm_T_grip = body_pose(d, palm).inverse() * world_T_gripper;
    const Eigen::Isometry3d palm_T_part_gripped = body_pose(d, palm).inverse() * part_pose(part);
    if (contact_depth(mm, d, fingers[0], body[part]) < -touch || contact_depth(mm, d, fingers[1], body[part]) < -touch) {
      result.outcome = PickOutcome::kMissed;
      return;
    }
    std::vector<int> on_top;
    for (int i = 0; i < n; ++i)
      if (i != part && body[i] >= 0 && contact_depth(mm, d, body[i], body[part]) > -touch &&
          part_pose(i).translation().z() > part_pose(part).translation().z())
        on_top.push_back(i);
    std::vector<double> z0;
    for (int i = 0; i < n; ++i) z0.push_back(part_pose(i).translation().z());
    const int lift_steps = static_cast<int>(std::lround(spec.lift_height / spec.lift_speed / spec.time_step));
    const int hold_steps = static_cast<int>(std::lround(spec.hold_time / spec.time_step));
    const int decide_steps = static_cast<int>(std::lround(kDecideTime / spec.time_step));
    const int lift_joint = mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "lift")];
    const Eigen::Vector3d grip_in_part = palm_T_part_gripped.inverse() * palm_T_grip.translation();
    auto drift = [&](double* slip, double* rotation) {
      const Eigen::Isometry3d now = body_pose(d, palm).inverse() * part_pose(part);
      *slip = (now * grip_in_part - palm_T_grip.translation()).norm();
      *rotation = angle_deg(palm_T_part_gripped.linear().transpose() * now.linear());
    };
    const double palm_z0 = d.qpos[lift_joint];
    bool broken = false, by_rotation = false;
    for (int k = 0, after = 0; k < lift_steps + hold_steps; ++k) {
      if (k < lift_steps) d.ctrl[2] += spec.lift_speed * kM * spec.time_step;  // the wrist's target height
      close_targets();
      step();
      if (k + 1 == lift_steps) record(true);
      double slip, rotation;
      drift(&slip, &rotation);
      if (!broken && (slip > spec.hold_slip || rotation > spec.hold_rotation)) {
        broken = true;
        by_rotation = rotation > spec.hold_rotation;
      }
      if (broken && ++after >= decide_steps) break;
    }
    record(true);
    drift(&result.hold_slip, &result.hold_rotation);
    result.lifted = part_pose(part).translation().z() - z0[part];
    const double palm_rise = (d.qpos[lift_joint] - palm_z0) / kM;
    for (int i = 0; i < n; ++i)
      if (i != part && part_pose(i).translation().z() - z0[i] > std::max(0.5 * palm_rise, kDraggedRise)) {
        result.outcome = PickOutcome::kDraggedNeighbour;
        result.neighbour_lifted = i;
        return;
      }
    if (!broken) {
      carried = true;
      held_at = part_pose(part);
      return;
    }
    if (by_rotation) result.outcome = PickOutcome::kRotatedOut;
    else if (!on_top.empty() && result.lifted < 0.5 * palm_rise) result.outcome = PickOutcome::kPinned;
    else result.outcome = PickOutcome::kSlipped;
  };
  phases();
  if (settle) {
    // the gripper (and a part it carries) leave the scene's contacts; the moving parts come to rest where they fall
    set_collisions(mm, palm, false);
    set_collisions(mm, fingers[0], false);
    set_collisions(mm, fingers[1], false);
    if (carried) set_collisions(mm, body[part], false);
    const double linear = kRestSpeed * kM, angular = kRestSpeed / 10.0;
    int resting = 0;
    for (double t = 0.0; t < spec.settle_time && resting < kRestSteps; t += spec.time_step) {
      step();
      bool all = true;
      for (int i = 0; i < n && all; ++i) {
        if (body[i] < 0 || (carried && i == part)) continue;
        const mjtNum* v = d.cvel + 6 * body[i];  // angular, then linear
        all = std::hypot(v[3], v[4], v[5]) < linear && std::hypot(v[0], v[1], v[2]) < angular;
      }
      resting = all ? resting + 1 : 0;
    }
    record(true);
    for (int i = 0; i < n; ++i) result.after.push_back(carried && i == part ? held_at : part_pose(i));
  }
  return result;
}

}  // namespace pinch::bin_picking
