// Status, contacts and q of one gripper pose.
#include "pinch/grasp/single_grasp.h"

#include "pinch/collide/gripper_collider.h"
#include "pinch/geom/cross_section.h"
#include "pinch/grasp/contacts.h"

namespace pinch::grasp {

SingleGrasp evaluate_grasp(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                           const Eigen::Isometry3d& pose) {
  SingleGrasp out;
  if (collide::GripperCollider(part.mesh, gripper).collides(pose)) {
    out.status = core::GraspStatus::kCollision;
    return out;
  }
  std::vector<geom::SectionSegment> section;
  out.status = contacts_at(geom::TriangleIndex(part.mesh), gripper, pose, params.epsilon, section, out.contacts);
  if (out.status != core::GraspStatus::kContacts) {
    out.contacts.clear();
    return out;
  }
  QualityModel m{params.mu, params.cone_edges, part.report.max_radius, part.report.centre_of_mass, pose.linear().col(2)};
  const auto w = contact_wrenches(out.contacts.data(), out.contacts.size(), m);
  out.quality = params.quality_method == core::QualityMethod::kQhull ? epsilon_qhull(w) : epsilon_support(w);
  return out;
}

}  // namespace pinch::grasp
