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

// One pick's state over the loaded scene: ids, the clock and the recorded frames, one method per phase.
class MujocoRun {
 public:
  MujocoRun(mjModel& mm, mjData& d, const PileModel::Impl& m, const core::Pile& pile, int part, const std::vector<bool>& moves,
            const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, PickResult& result)
      : mm_(mm), d_(d), pile_(pile), part_(part), gripper_(gripper), spec_(spec), frame_every_(frame_every), result_(result),
        n_(static_cast<int>(pile.poses.size())), body_(n_, -1), part_T_body_(Eigen::Translation3d(m.centre_of_mass)) {
    for (int i = 0; i < n_; ++i)
      if (moves[i]) body_[i] = mj_name2id(&mm, mjOBJ_BODY, ("p" + std::to_string(i)).c_str());
    palm_ = mj_name2id(&mm, mjOBJ_BODY, "palm");
    fingers_[0] = mj_name2id(&mm, mjOBJ_BODY, "finger0");
    fingers_[1] = mj_name2id(&mm, mjOBJ_BODY, "finger1");
    slide_[0] = mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "slide0")];
    slide_[1] = mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "slide1")];
    lift_ = mm.jnt_qposadr[mj_name2id(&mm, mjOBJ_JOINT, "lift")];
    // the fingers' targets run on past the middle by as much as the servo needs to press with F there
    travel_ = 0.5 * gripper.max_opening * kM + 2.0 * spec.finger_force / mm.actuator_gainprm[0];
    mj_forward(&mm, &d);
    record(true);
  }

  /// Closing, then the check that both pads are on the part. False: missed.
  bool close() {
    result_.grip_width = close_fingers(gripper_, spec_, time_, [&] { close_targets(), step(); },
                                       [&] { return d_.qpos[slide_[0]] - d_.qpos[slide_[1]]; });
    record(true);
    if (contact_depth(mm_, d_, fingers_[0], body_[part_]) < -kTouch || contact_depth(mm_, d_, fingers_[1], body_[part_]) < -kTouch) {
      result_.outcome = PickOutcome::kMissed;
      return false;
    }
    return true;
  }

  /// The lift straight up and the hold, with the Bullet pick's tolerances and reasons; true when held.
  bool lift_and_hold(const Eigen::Isometry3d& world_T_gripper);

  /// The gripper (and a part it carries) leave the scene's contacts; the moving parts come to rest where they fall.
  void settle(bool carried, const Eigen::Isometry3d& held_at);

  Eigen::Isometry3d part_pose(int i) const {
    return body_[i] < 0 ? pile_.poses[i] : Eigen::Isometry3d(body_pose(d_, body_[i]) * part_T_body_.inverse());
  }

 private:
  static constexpr double kTouch = 0.5 * kM;  // m: a pad this near the part touches it

  void record(bool always) {
    if (frame_every_ <= 0 || (!always && step_count_ % frame_every_)) return;
    PickFrame frame;
    frame.time = time_;
    for (int i = 0; i < n_; ++i) frame.parts.push_back(part_pose(i));
    frame.gripper = {body_pose(d_, fingers_[0]), body_pose(d_, fingers_[1]), body_pose(d_, palm_)};
    result_.frames.push_back(std::move(frame));
  }
  void step() {
    mj_step(&mm_, &d_);
    time_ += spec_.time_step;
    ++step_count_;
    record(false);
  }
  // the fingers' targets close at the closing speed (finger 1, at -x, closes along +x)
  void close_targets() {
    const double closing = spec_.closing_speed * kM * spec_.time_step;
    d_.ctrl[0] = std::min(travel_, d_.ctrl[0] + closing);
    d_.ctrl[1] = std::max(-travel_, d_.ctrl[1] - closing);
  }

  mjModel& mm_;
  mjData& d_;
  const core::Pile& pile_;
  const int part_;
  const core::GripperSpec& gripper_;
  const PickSpec& spec_;
  const int frame_every_;
  PickResult& result_;
  const int n_;
  std::vector<int> body_;
  const Eigen::Isometry3d part_T_body_;
  int palm_ = -1, fingers_[2] = {-1, -1}, slide_[2] = {0, 0}, lift_ = 0;
  double travel_ = 0.0, time_ = 0.0;
  int step_count_ = 0;
};

bool MujocoRun::lift_and_hold(const Eigen::Isometry3d& world_T_gripper) {
  const Eigen::Isometry3d palm_T_grip = body_pose(d_, palm_).inverse() * world_T_gripper;
  const Eigen::Isometry3d palm_T_part_gripped = body_pose(d_, palm_).inverse() * part_pose(part_);
  std::vector<int> on_top;  // neighbours lying on the part when the lift starts: their centre higher, touching it
  for (int i = 0; i < n_; ++i)
    if (i != part_ && body_[i] >= 0 && contact_depth(mm_, d_, body_[i], body_[part_]) > -kTouch &&
        part_pose(i).translation().z() > part_pose(part_).translation().z())
      on_top.push_back(i);
  std::vector<double> z0;
  for (int i = 0; i < n_; ++i) z0.push_back(part_pose(i).translation().z());
  const int lift_steps = static_cast<int>(std::lround(spec_.lift_height / spec_.lift_speed / spec_.time_step));
  const int hold_steps = static_cast<int>(std::lround(spec_.hold_time / spec_.time_step));
  const int decide_steps = static_cast<int>(std::lround(kDecideTime / spec_.time_step));
  const Eigen::Vector3d grip_in_part = palm_T_part_gripped.inverse() * palm_T_grip.translation();
  auto drift = [&](double* slip, double* rotation) {
    const Eigen::Isometry3d now = body_pose(d_, palm_).inverse() * part_pose(part_);
    *slip = (now * grip_in_part - palm_T_grip.translation()).norm();
    *rotation = angle_deg(palm_T_part_gripped.linear().transpose() * now.linear());
  };
  const double palm_z0 = d_.qpos[lift_];
  bool broken = false, by_rotation = false;
  for (int k = 0, after = 0; k < lift_steps + hold_steps; ++k) {
    if (k < lift_steps) d_.ctrl[2] += spec_.lift_speed * kM * spec_.time_step;  // the wrist's target height
    close_targets();
    step();
    if (k + 1 == lift_steps) record(true);
    double slip, rotation;
    drift(&slip, &rotation);
    if (!broken && (slip > spec_.hold_slip || rotation > spec_.hold_rotation)) {
      broken = true;
      by_rotation = rotation > spec_.hold_rotation;
    }
    if (broken && ++after >= decide_steps) break;
  }
  record(true);
  drift(&result_.hold_slip, &result_.hold_rotation);
  result_.lifted = part_pose(part_).translation().z() - z0[part_];
  const double palm_rise = (d_.qpos[lift_] - palm_z0) / kM;
  for (int i = 0; i < n_; ++i)
    if (i != part_ && part_pose(i).translation().z() - z0[i] > std::max(0.5 * palm_rise, kDraggedRise)) {
      result_.outcome = PickOutcome::kDraggedNeighbour;
      result_.neighbour_lifted = i;
      return false;
    }
  if (!broken) return true;
  if (by_rotation) result_.outcome = PickOutcome::kRotatedOut;
  else if (!on_top.empty() && result_.lifted < 0.5 * palm_rise) result_.outcome = PickOutcome::kPinned;
  else result_.outcome = PickOutcome::kSlipped;
  return false;
}

void MujocoRun::settle(bool carried, const Eigen::Isometry3d& held_at) {
  for (int b : {palm_, fingers_[0], fingers_[1]}) set_collisions(mm_, b, false);
  if (carried) set_collisions(mm_, body_[part_], false);
  const double linear = kRestSpeed * kM, angular = kRestSpeed / 10.0;
  int resting = 0;
  for (double t = 0.0; t < spec_.settle_time && resting < kRestSteps; t += spec_.time_step) {
    step();
    bool all = true;
    for (int i = 0; i < n_ && all; ++i) {
      if (body_[i] < 0 || (carried && i == part_)) continue;
      const mjtNum* v = d_.cvel + 6 * body_[i];  // angular, then linear
      all = std::hypot(v[3], v[4], v[5]) < linear && std::hypot(v[0], v[1], v[2]) < angular;
    }
    resting = all ? resting + 1 : 0;
  }
  record(true);
  for (int i = 0; i < n_; ++i) result_.after.push_back(carried && i == part_ ? held_at : part_pose(i));
}

PickResult run_mujoco_phases(mjModel& mm, mjData& d, const PileModel::Impl& m, const core::Pile& pile, int part,
                             const std::vector<bool>& moves, const Eigen::Isometry3d& world_T_gripper,
                             const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                             PickResult result) {
  MujocoRun run(mm, d, m, pile, part, moves, gripper, spec, frame_every, result);
  const bool held = run.close() && run.lift_and_hold(world_T_gripper);
  const Eigen::Isometry3d held_at = run.part_pose(part);
  if (settle) run.settle(held, held_at);
  return result;
}

}  // namespace pinch::bin_picking
