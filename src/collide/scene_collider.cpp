// FCL broadphase over the pile's parts; analytic half-space tests for the ground and the walls.
#include "pinch/collide/scene_collider.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <limits>

#include "part_bvh.h"

namespace pinch::collide {

struct SceneCollider::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> part;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  GripperSolids solids;
  std::vector<Eigen::Isometry3d> poses;
  BinWalls walls;
};

struct PartModel::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> bvh;
};

PartModel::PartModel(const core::Mesh& part) : impl_(std::make_shared<Impl>()) { impl_->bvh = make_part_bvh(part); }
PartModel::~PartModel() = default;

SceneCollider::SceneCollider(const core::Mesh& part, const std::vector<Eigen::Isometry3d>& poses,
                             const core::GripperSpec& gripper, const BinWalls& walls)
    : SceneCollider(PartModel(part), poses, gripper, walls) {}

SceneCollider::SceneCollider(const PartModel& model, const std::vector<Eigen::Isometry3d>& poses,
                             const core::GripperSpec& gripper, const BinWalls& walls)
    : impl_(new Impl) {
  impl_->part = model.impl_->bvh;
  impl_->poses = poses;
  impl_->walls = walls;
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(impl_->part, poses[i]));
    impl_->objects.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i + 1)));  // 0 marks the probe
    raw.push_back(impl_->objects.back().get());
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  impl_->solids = make_gripper_solids(gripper);
}

SceneCollider::~SceneCollider() = default;

namespace {
struct Query {
  int ignore;
  int hit = -1;
};
bool on_pair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* q = static_cast<Query*>(data);
  if (q->hit < 0) q->hit = part_hit(a, b, q->ignore);
  return q->hit >= 0;  // true stops the broadphase: the first blocker is enough
}
Blocker of_query(const Query& q) { return q.hit >= 0 ? Blocker::of_part(q.hit) : Blocker{}; }

// corners of a box in the world
std::array<Eigen::Vector3d, 8> corners(const Eigen::Isometry3d& T, const Eigen::Vector3d& h) {
  std::array<Eigen::Vector3d, 8> c;
  for (int k = 0; k < 8; ++k) c[k] = T * Eigen::Vector3d((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
  return c;
}
}  // namespace

std::string_view name(Blocker::Kind kind) {
  switch (kind) {
    case Blocker::Kind::kFree: return "free";
    case Blocker::Kind::kGround: return "ground";
    case Blocker::Kind::kWall: return "wall";
    case Blocker::Kind::kUnreachable: return "unreachable";
    case Blocker::Kind::kPart: return "part";
  }
  return "unknown";
}

std::string describe(const Blocker& b) {
  switch (b.kind) {
    case Blocker::Kind::kFree: return "nothing";
    case Blocker::Kind::kGround: return "the ground";
    case Blocker::Kind::kWall: return "a bin wall";
    case Blocker::Kind::kUnreachable: return "a direction out of reach";
    case Blocker::Kind::kPart: return "part " + std::to_string(b.part);
  }
  return "unknown";
}

Blocker SceneCollider::blocker(const Eigen::Isometry3d& world_T_gripper, int ignore) const {
  // ground and walls: a box meets a half-space exactly when one of its corners is inside it, a mesh when one of
  // its vertices is; a mesh whose bounding box is clear is clear
  using Kind = Blocker::Kind;
  const auto below = [&](const Eigen::Vector3d& c) -> Blocker {
    if (c.z() < 0.0) return {Kind::kGround};
    if (impl_->walls.present && c.z() < impl_->walls.height &&
        (std::abs(c.x()) > impl_->walls.half_width || std::abs(c.y()) > impl_->walls.half_width))
      return {Kind::kWall};
    return {};
  };
  for (int k = 0; k < 3; ++k) {
    const core::GripperBox& box = impl_->solids.boxes[k];
    const Eigen::Isometry3d T = world_T_gripper * Eigen::Translation3d(box.centre);
    Blocker hit;
    for (const auto& c : corners(T, box.half_extent))
      if (!(hit = below(c)).free()) break;
    if (hit.free()) continue;
    if (impl_->solids.vertices[k].empty()) return hit;
    for (const auto& v : impl_->solids.vertices[k])
      if (const Blocker h = below(world_T_gripper * v); !h.free()) return h;
  }
  for (int k = 0; k < 3; ++k) {
    fcl::CollisionObjectd probe(impl_->solids.shapes[k], world_T_gripper * Eigen::Translation3d(impl_->solids.offsets[k]));
    probe.computeAABB();
    Query q{ignore};
    impl_->manager.collide(&probe, &q, on_pair);
    if (q.hit >= 0) return of_query(q);
  }
  return {};
}

Blocker SceneCollider::part_blocker(int index, const Eigen::Isometry3d& world_T_part) const {
  fcl::CollisionObjectd probe(impl_->part, world_T_part);
  probe.computeAABB();
  Query q{index};
  impl_->manager.collide(&probe, &q, on_pair);
  return of_query(q);
}

std::vector<int> SceneCollider::parts_touching(int index) const {
  struct All {
    int ignore;
    std::vector<int> hits;
  } all{index, {}};
  fcl::CollisionObjectd probe(impl_->part, impl_->poses[index]);
  probe.computeAABB();
  impl_->manager.collide(&probe, &all, [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* q = static_cast<All*>(data);
    const int i = part_hit(a, b, q->ignore);
    if (i >= 0) q->hits.push_back(i);
    return false;
  });
  std::sort(all.hits.begin(), all.hits.end());
  return all.hits;
}

std::vector<std::array<int, 2>> SceneCollider::intersecting_triangles(int a, int b) const {
  fcl::CollisionRequestd request(std::numeric_limits<int>::max() / 2, false);  // every pair, no contact geometry
  fcl::CollisionResultd result;
  fcl::collide(impl_->objects[a].get(), impl_->objects[b].get(), request, result);
  std::vector<std::array<int, 2>> out;
  out.reserve(result.numContacts());
  for (std::size_t k = 0; k < result.numContacts(); ++k) {
    const auto& c = result.getContact(k);
    out.push_back({static_cast<int>(c.b1), static_cast<int>(c.b2)});  // mesh-mesh keeps the arguments' order
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace pinch::collide
