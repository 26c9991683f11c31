// Contact patches of a grasp set, and λ for a part's real pose in the pile (grasp_loads.h).
#include "pinch/bin_picking/grasp_loads.h"

#include <atomic>

#include "pinch/core/parallel.h"
#include "pinch/grasp/contacts.h"

namespace pinch::bin_picking {

grasp::LoadResistance GraspLoads::in_pile(std::size_t g, const Eigen::Matrix3d& world_R_part) const {
  return in_pile(lines[g], world_R_part);
}

grasp::LoadResistance GraspLoads::in_pile(const grasp::PinchLine& line, const Eigen::Matrix3d& world_R_part) const {
  return grasp::load_resistance(line, world_R_part.transpose() * Eigen::Vector3d(0, 0, -1), model);
}

grasp::PinchLine GraspLoads::line_at(const Eigen::Isometry3d& part_T_gripper) const {
  std::vector<geom::SectionSegment> section;
  std::vector<core::Contact> contacts;
  if (!triangles || grasp::contacts_at(*triangles, gripper, part_T_gripper, epsilon, section, contacts) != core::GraspStatus::kContacts)
    return {};
  return grasp::pinch_line(contacts.data(), contacts.size(), part_T_gripper);
}

GraspLoads make_grasp_loads(const geom::Part& part, const core::GripperSpec& gripper, double epsilon, const PickSpec& spec,
                            const std::vector<Eigen::Isometry3d>& grasps, int threads) {
  GraspLoads out;
  out.model.grip_force = spec.finger_force;
  out.model.mu = spec.mu;
  out.model.pad_radius = core::pad_contact_radius(gripper);
  out.model.mass = spec.density * part.report.volume * 1e-9;  // kg/m³ · mm³
  out.model.lift_acceleration = spec.lift_acceleration;
  out.model.centre_of_mass = part.report.centre_of_mass;
  out.triangles = std::make_shared<const geom::TriangleIndex>(part.mesh);
  out.gripper = gripper;
  out.epsilon = epsilon;
  // a pool closed under a scan's symmetries has tens of thousands of grasps, each a section of the whole mesh
  out.lines.resize(grasps.size());
  std::atomic<std::size_t> next{0};
  core::run_workers(threads, grasps.size(), [&] {
    for (std::size_t g; (g = next++) < grasps.size();) out.lines[g] = out.line_at(grasps[g]);
  });
  return out;
}

}  // namespace pinch::bin_picking
