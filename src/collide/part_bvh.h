// Shared FCL helpers of the collide module: a part mesh as an OBBRSS BVH, and a pair test that reports the part hit.
#pragma once
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <array>
#include <memory>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"

namespace pinch::collide {

/// FCL's BVH model whose local bounding box is computed once, when it is built. FCL's CollisionObject recomputes
/// it over every vertex each time one is made, and a pile makes one per part and probe: a scan's million vertices
/// a time. Nothing moves a model's vertices after it is built, so the box stays right (and shared models across
/// threads are only read).
class PartBvh : public fcl::BVHModel<fcl::OBBd> {
 public:
  void computeLocalAABB() override {
    if (computed_) return;
    fcl::BVHModel<fcl::OBBd>::computeLocalAABB();
    computed_ = true;
  }

 private:
  bool computed_ = false;
};

inline std::shared_ptr<fcl::BVHModel<fcl::OBBd>> make_part_bvh(const core::Mesh& mesh) {
  auto bvh = std::make_shared<PartBvh>();
  std::vector<fcl::Vector3d> v(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> t;
  t.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) t.emplace_back(f[0], f[1], f[2]);
  bvh->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  bvh->addSubModel(v, t);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

/// The fully opened gripper's three solids as FCL geometry, each placed by an offset in the gripper frame: boxes
/// centred at their box's centre, or a described gripper's meshes (their BVHs in G, offset zero). FCL tests a mesh
/// against a mesh by their triangles, so a solid wholly inside the part without crossing its surface is not seen;
/// the box gripper's boxes are solid.
struct GripperSolids {
  std::array<std::shared_ptr<fcl::CollisionGeometryd>, 3> shapes;
  std::array<Eigen::Vector3d, 3> offsets;
  std::array<core::GripperBox, 3> boxes;            ///< the solids or their bounding boxes
  std::array<std::vector<Eigen::Vector3d>, 3> vertices;  ///< a described gripper's mesh vertices, for the ground test
};

inline GripperSolids make_gripper_solids(const core::GripperSpec& g) {
  GripperSolids s;
  s.boxes = core::open_gripper_solids(g);
  for (int k = 0; k < 3; ++k) {
    if (g.meshes) {
      s.shapes[k] = make_part_bvh(g.meshes->solids[k]);
      s.offsets[k] = Eigen::Vector3d::Zero();
      s.vertices[k] = g.meshes->solids[k].vertices;
    } else {
      s.shapes[k] = std::make_shared<fcl::Boxd>(2.0 * s.boxes[k].half_extent);
      s.offsets[k] = s.boxes[k].centre;
    }
  }
  return s;
}

/// Broadphase pair (a, b): one is a pile part carrying (index + 1) as user data, the other the probe (nullptr).
/// Returns the part's index when the narrow phase finds contact and the part is not `ignore`, else -1.
inline int part_hit(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, int ignore) {
  fcl::CollisionObjectd* part = a->getUserData() ? a : b;
  fcl::CollisionObjectd* probe = part == a ? b : a;
  const int index = static_cast<int>(reinterpret_cast<std::intptr_t>(part->getUserData())) - 1;
  if (index == ignore) return -1;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(probe, part, request, result);
  return result.isCollision() ? index : -1;
}

}  // namespace pinch::collide
