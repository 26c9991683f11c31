// Simulated picks in MuJoCo (pick.h): the same approach, closing, lift and hold as Bullet's, with MuJoCo's own
// contact friction at the pads (condim 6, elliptic cones) instead of a grip joint.
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <sstream>

#include "mujoco_scene.h"
#include "pinch/core/error.h"

namespace pinch::bin_picking {

namespace {

constexpr double kM = 1e-3;  // MuJoCo works in SI: metres
// the robot's wrist: its mass and its position servo along the lift (critically damped by the joint's damping, which
// MuJoCo's Euler step integrates implicitly; kp·dt²/m stays well below 1)
constexpr double kPalmMass = 5.0;  // kg
constexpr double kLiftStiffness = 1.0e5;  // N/m: its sag under the part and itself, about 0.5 mm
// the pads' contacts: MuJoCo's default time constant, and an impedance near 1 so that friction barely creeps
constexpr double kPadTimeConstant = 0.02;  // s

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
// MuJoCo's quaternions are w first
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}
std::string pose_attrs(const Eigen::Isometry3d& T) {
  return " pos=\"" + vec(T.translation() * kM) + "\" quat=\"" + quat(T.linear()) + "\"";
}
std::string mesh_asset(const std::string& name, const std::vector<Eigen::Vector3d>& m_points) {
  std::string s = "<mesh name=\"" + name + "\" vertex=\"";
  for (const auto& p : m_points) s += vec(p) + " ";
  return s + "\"/>\n";
}
// box inertia of the points' bounding box (as Bullet's compound shape takes it), kg·m²
Eigen::Vector3d box_inertia(const std::vector<std::vector<btVector3>>& hulls, double mass) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const auto& h : hulls)
    for (const auto& p : h) lo = lo.cwiseMin(Eigen::Vector3d(p.x(), p.y(), p.z())), hi = hi.cwiseMax(Eigen::Vector3d(p.x(), p.y(), p.z()));
  const Eigen::Vector3d e = hi - lo;
  return mass / 12.0 * Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y());
}

void quiet_warning(const char*) {}

// The gripper's bodies, the jaws' coupling and the actuators, closing `x`'s worldbody.
void gripper_xml(std::ostringstream& x, const Eigen::Isometry3d& world_T_gripper, const core::GripperSpec& gripper,
                 const PickSpec& spec) {
  const auto solids = core::open_gripper_solids(gripper);
  const double a = core::pad_contact_radius(gripper) * kM, mu = spec.mu;
  // collision bits: the ground and walls 1, the pads 2, the parts both: the pads touch parts only (the approach
  // check has kept the open gripper clear of the ground and the walls; a wrist resting on its fingertips would drag
  // them along the ground). The pads' soft contact: μ tangential; torsion from the contact points' spread over the
  // patch (mujoco_box_hull.cpp puts a one-point contact's on a disc of radius a), each point's own torsional
  // coefficient negligible, as a resolved patch would count its torque twice; a rolling (the pressure's centre at
  // the disc's rim)
  const std::string pad_friction = num(mu) + " " + num(1e-4 * mu * a) + " " + num(a);
  auto solid_geom = [&](int k, const char* extra) {
    // a described hand's palm is its hull; every pad is its bounding box, whose contacts with the part's pieces
    // mujoco_box_hull.cpp computes
    if (gripper.meshes && k == 2) return "<geom type=\"mesh\" mesh=\"solid" + std::to_string(k) + "\"" + extra + "/>\n";
    return "<geom type=\"box\" size=\"" + vec(solids[k].half_extent * kM) + "\"" + extra + "/>\n";
  };
  const Eigen::Isometry3d world_T_palm = world_T_gripper * Eigen::Translation3d(solids[2].centre);
  // the robot's wrist: a slide along world z on a stiff velocity servo (a teleported mocap body would move the
  // fingers without a velocity, which friction does not follow)
  x << "<body name=\"palm\"" << pose_attrs(world_T_palm) << "><joint name=\"lift\" type=\"slide\" axis=\""
    << vec(world_T_palm.linear().transpose() * Eigen::Vector3d::UnitZ()) << "\" damping=\""
    << num(2.0 * std::sqrt(kLiftStiffness * kPalmMass)) << "\"/><inertial pos=\"0 0 0\" mass=\""
    << num(kPalmMass) << "\" diaginertia=\"1e-3 1e-3 1e-3\"/>\n" << solid_geom(2, " condim=\"3\"");
  const double travel = 0.5 * gripper.max_opening * kM;
  // stiff as MuJoCo's explicit step allows for the finger's mass (kp·dt²/m = 1/4), critically damped by the slide
  const double finger_stiffness = 0.25 * spec.finger_mass / (spec.time_step * spec.time_step);
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d at = (solids[f].centre - solids[2].centre) * kM;
    x << "<body name=\"finger" << f << "\" pos=\"" << vec(at) << "\"><joint name=\"slide" << f
      << "\" type=\"slide\" axis=\"1 0 0\" limited=\"true\" range=\"" << (f == 0 ? "0 " + num(travel) : num(-travel) + " 0")
      << "\" damping=\"" << num(2.0 * std::sqrt(finger_stiffness * spec.finger_mass)) << "\"/><inertial pos=\"0 0 0\" mass=\"" << num(spec.finger_mass) << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n"
      << solid_geom(f, (" name=\"pad" + std::to_string(f) + "\" contype=\"2\" conaffinity=\"2\" condim=\"6\" friction=\"" + pad_friction + "\" solref=\"" +
                        num(kPadTimeConstant) + " 1\" solimp=\"0.99 0.999 0.001\"").c_str())
      << "</body>\n";
  }
  // the jaws move together, as one drive's rack and pinion makes them: the grip centre stays on the palm
  x << "</body>\n</worldbody>\n<equality><joint joint1=\"slide1\" joint2=\"slide0\" polycoef=\"0 -1 0 0 0\"/></equality>\n<actuator>\n";
  // each finger: a position servo whose target closes at the closing speed, its force limited to F; stalled on the
  // part, the target runs on and the finger presses with F
  for (int f = 0; f < 2; ++f)
    x << "<position joint=\"slide" << f << "\" kp=\"" << num(finger_stiffness) << "\" forcelimited=\"true\" forcerange=\""
      << num(-spec.finger_force) << " " << num(spec.finger_force) << "\"/>\n";
  x << "<position joint=\"lift\" kp=\"" << num(kLiftStiffness) << "\"/>\n";
  x << "</actuator>\n</mujoco>\n";
}

// The scene as MJCF: ground (and walls), the pile (the part and its neighbours free, the rest static), the palm as a
// wrist on a vertical slide whose fingers slide along its x on force-limited velocity servos.
std::string scene_xml(const PileModel::Impl& m, const core::Pile& pile, const std::vector<bool>& moves,
                      const Eigen::Isometry3d& world_T_gripper, const core::GripperSpec& gripper, const PickSpec& spec,
                      double mass) {
  const auto solids = core::open_gripper_solids(gripper);
  const double mu = spec.mu;
  std::ostringstream x;
  x << "<mujoco model=\"pinch-pick\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"" << num(spec.time_step) << "\" gravity=\"0 0 -9.81\" cone=\"elliptic\" impratio=\"50\"/>\n"
    << "<size nconmax=\"400\" njmax=\"1600\"/>\n<asset>\n";
  for (std::size_t k = 0; k < m.hulls.size(); ++k) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : m.hulls[k]) pts.emplace_back(p.x(), p.y(), p.z());
    x << mesh_asset("hull" + std::to_string(k), pts);
  }
  if (gripper.meshes)
    for (int k = 2; k < 3; ++k) {
      std::vector<Eigen::Vector3d> pts;
      for (const auto& v : k == 2 ? gripper.meshes->solids[2].vertices : gripper.meshes->pads[k].vertices)
        pts.push_back((v - solids[k].centre) * kM);
      x << mesh_asset("solid" + std::to_string(k), pts);
    }
  x << "</asset>\n<worldbody>\n";
  // parts on parts μ², as Bullet's product of the two; the ground's 0.6·μ likewise (MuJoCo takes the larger)
  x << "<geom type=\"plane\" size=\"5 5 0.1\" friction=\"" << num(0.6 * mu) << " 0 0\"/>\n";
  if (pile.spec.walls.present) {
    const double w = pile.spec.walls.half_width * kM, h = pile.spec.walls.height * kM, t = 0.01;
    for (int k = 0; k < 4; ++k) {
      const double s = (k % 2 ? 1 : -1) * (w + t);
      const Eigen::Vector3d at = k < 2 ? Eigen::Vector3d(s, 0, h / 2) : Eigen::Vector3d(0, s, h / 2);
      const Eigen::Vector3d half = k < 2 ? Eigen::Vector3d(t, w + 2 * t, h / 2) : Eigen::Vector3d(w + 2 * t, t, h / 2);
      x << "<geom type=\"box\" pos=\"" << vec(at) << "\" size=\"" << vec(half) << "\" friction=\"" << num(0.6 * mu) << " 0 0\"/>\n";
    }
  }
  const Eigen::Isometry3d part_T_body(Eigen::Translation3d(m.centre_of_mass));
  const Eigen::Vector3d inertia = box_inertia(m.hulls, mass);
  auto part_geoms = [&](const Eigen::Isometry3d& at, const std::string& prefix) {
    for (std::size_t k = 0; k < m.hulls.size(); ++k)
      x << "<geom name=\"" << prefix << "_" << k << "\" type=\"mesh\" mesh=\"hull" << k << "\" condim=\"3\" friction=\""
        << num(mu * mu) << " 0 0\" contype=\"3\" conaffinity=\"3\"" << pose_attrs(at) << "/>\n";
  };
  for (std::size_t i = 0; i < pile.poses.size(); ++i) {
    const Eigen::Isometry3d at = pile.poses[i] * part_T_body;
    if (!moves[i]) {
      part_geoms(at, "s" + std::to_string(i));
      continue;
    }
    x << "<body name=\"p" << i << "\"" << pose_attrs(at) << "><freejoint/><inertial pos=\"0 0 0\" mass=\"" << num(mass)
      << "\" diaginertia=\"" << vec(inertia) << "\"/>\n";
    part_geoms(Eigen::Isometry3d::Identity(), "p" + std::to_string(i));
    x << "</body>\n";
  }
  gripper_xml(x, world_T_gripper, gripper, spec);
  return x.str();
}

}  // namespace

MujocoScene load_scene(const std::string& xml, const core::Pile& pile) {
  // MuJoCo's hooks are process globals: set once, before any pick's step reads them on any thread. Warnings
  // (contact buffer, instability) are read from mjData, not printed
  static std::once_flag hooks;
  std::call_once(hooks, [] {
    mju_user_warning = quiet_warning;
    use_box_hull_contacts();
  });
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "pick.xml", static_cast<int>(xml.size())) != 0)
    throw core::InputError(pile.part_file, "", "MuJoCo: cannot hold the pick's scene");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "pick.xml")], xml.data(), xml.size());
  char error[1000] = "";
  MujocoScene s;
  s.model.reset(mj_loadXML("pick.xml", vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!s.model) throw core::InputError(pile.part_file, "", std::string("MuJoCo cannot build the part: ") + error);
  s.data.reset(mj_makeData(s.model.get()));
  return s;
}

PickResult pick_in_mujoco(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                          const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                          const std::vector<int>& neighbours, PickResult result) {
  std::vector<bool> moves(pile.poses.size(), false);
  moves[part] = true;
  for (int j : neighbours) moves[j] = true;
  MujocoScene scene = load_scene(scene_xml(m, pile, moves, world_T_gripper, gripper, spec, result.mass), pile);
  return run_mujoco_phases(*scene.model, *scene.data, m, pile, part, moves, world_T_gripper, gripper, spec, frame_every,
                           settle, std::move(result));
}

}  // namespace pinch::bin_picking
