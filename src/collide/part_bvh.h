// Shared FCL helpers of the collide module: a part mesh as an OBBRSS BVH, and a pair test that reports the part hit.
#pragma once
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

#include <memory>

#include "pinch/core/mesh.h"

namespace pinch::collide {

inline std::shared_ptr<fcl::BVHModel<fcl::OBBd>> make_part_bvh(const core::Mesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBd>>();
  std::vector<fcl::Vector3d> v(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> t;
  t.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) t.emplace_back(f[0], f[1], f[2]);
  bvh->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  bvh->addSubModel(v, t);
  bvh->endModel();
  return bvh;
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
