// Contact patches of a grasp set, and λ for a part's real pose in the pile (grasp_loads.h).
#include "pinch/bin_picking/grasp_loads.h"

#include "pinch/geom/cross_section.h"
#include "pinch/grasp/contacts.h"

namespace pinch::bin_picking {

grasp::LoadResistance GraspLoads::in_pile(std::size_t g, const Eigen::Matrix3d& world_R_part) const {
  if (!has_contacts[g]) return {};
  const Eigen::Vector3d gravity = world_R_part.transpose() * Eigen::Vector3d(0, 0, -1);
  const auto [f, m] = grasp::load_wrench(origin[g], gravity, model);
  return grasp::load_resistance_closed_form(f, m, axis[g], model);
}

GraspLoads make_grasp_loads(const geom::Part& part, const core::GripperSpec& gripper, double epsilon, const PickSpec& spec,
                            const std::vector<Eigen::Isometry3d>& grasps) {
  GraspLoads out;
  out.model.grip_force = spec.finger_force;
  out.model.mu = spec.mu;
  out.model.pad_radius = core::pad_contact_radius(gripper);
  out.model.mass = spec.density * part.report.volume * 1e-9;  // kg/m³ · mm³
  out.model.lift_acceleration = spec.lift_acceleration;
  out.model.centre_of_mass = part.report.centre_of_mass;
  const core::GraspRegion region = core::grasp_region(gripper);
  const double reach = core::grasp_region_radius(gripper) + 1e-6;
  std::vector<geom::SectionSegment> section;
  std::vector<core::Contact> contacts;
  for (const Eigen::Isometry3d& pose : grasps) {
    section.clear();
    contacts.clear();
    geom::slice_plane(part.mesh, geom::triangles_near(part.mesh, pose.translation(), reach), pose, section);
    const bool ok = grasp::find_contacts(section, part.mesh, pose, region, epsilon, contacts) == core::GraspStatus::kContacts;
    Eigen::Vector3d c[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    int n[2] = {0, 0};
    for (const core::Contact& k : contacts) c[k.finger == 2] += k.point, ++n[k.finger == 2];
    out.has_contacts.push_back(ok && n[0] > 0 && n[1] > 0);
    out.origin.push_back(out.has_contacts.back() ? Eigen::Vector3d(0.5 * (c[0] / n[0] + c[1] / n[1])) : pose.translation());
    out.axis.push_back(pose.linear().col(0));
  }
  return out;
}

}  // namespace pinch::bin_picking
