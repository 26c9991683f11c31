// FCL broadphase over the pile's parts; analytic half-space tests for the ground and the walls; the box gripper's
// boxes against each part's triangle tree.
#include "pinch/collide/scene_collider.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "part_bvh.h"
#include "triangle_tree.h"

#include <libqhull_r/qhull_ra.h>  // last: its True, False and helper macros

namespace pinch::collide {

struct SceneCollider::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> part;
  std::shared_ptr<const TriangleTree> tree;
  std::vector<Eigen::AlignedBox3d> world_boxes;  ///< per part: its vertices' bounds in the world
  std::vector<Eigen::Isometry3d> part_T_world;
  bool solid_boxes = false;  ///< the box gripper: its solids are boxes, tested against the triangle trees
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  GripperSolids solids;
  core::GripperBox closing;  ///< gripper frame: the space the open fingers sweep as they close
  std::vector<Eigen::Isometry3d> poses;
  BinWalls walls;
  HeightMap height_map;
};

struct PartModel::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> bvh;
  std::shared_ptr<const TriangleTree> tree;
  /// the vertices of the hull of the part's vertices, and how far (mm) any vertex may lie outside it: a box about
  /// them, grown by that, holds the part at any pose, and a scan's million vertices are not walked per pose
  std::vector<Eigen::Vector3d> hull;
  double outside = 0.0;
};

namespace {
// The vertices of the convex hull of `points` (qhull's, as input points) and qhull's bound on how far outside it
// an input point may lie; all the points (and 0) where qhull cannot build a hull (a flat or tiny part).
std::pair<std::vector<Eigen::Vector3d>, double> hull_of(const std::vector<Eigen::Vector3d>& points) {
  std::vector<coordT> coords(points.size() * 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[i * 3 + k] = points[i][k];
  static thread_local FILE* sink = std::fopen("/dev/null", "w");
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, sink);
  char options[] = "qhull";
  std::pair<std::vector<Eigen::Vector3d>, double> out{points, 0.0};
  if (points.size() >= 4 && qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, sink) == qh_ERRnone) {
    std::vector<int> ids;
    vertexT* vertex;
    FORALLvertices ids.push_back(qh_pointid(qh, vertex->point));
    std::sort(ids.begin(), ids.end());
    out.first.clear();
    for (int id : ids) out.first.push_back(points[static_cast<std::size_t>(id)]);
    out.second = qh->max_outside + qh->DISTround;
  }
  int curlong = 0, totlong = 0;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &curlong, &totlong);
  return out;
}
}  // namespace

PartModel::PartModel(const core::Mesh& part) : impl_(std::make_shared<Impl>()) {
  impl_->bvh = make_part_bvh(part);
  impl_->tree = std::make_shared<const TriangleTree>(part);
  std::tie(impl_->hull, impl_->outside) = hull_of(part.vertices);
  // and the rounding of T * v, some 1e-16 of the coordinates, far below this
  const core::Bounds b = core::bounds(part);
  if (!part.vertices.empty()) impl_->outside += 1e-9 * (b.diagonal() + b.max.cwiseAbs().maxCoeff() + b.min.cwiseAbs().maxCoeff());
}
PartModel::~PartModel() = default;

namespace {
// the space between the open fingers' inner faces, as long and as wide as both fingers reach (gripper frame)
core::GripperBox closing_space(const core::GripperSpec& gripper) {
  const std::array<core::GripperBox, 3> open = core::open_gripper_solids(gripper);
  const auto lo = [&](int k) -> Eigen::Vector3d { return open[k].centre - open[k].half_extent; };
  const auto hi = [&](int k) -> Eigen::Vector3d { return open[k].centre + open[k].half_extent; };
  Eigen::Vector3d from = lo(0).cwiseMax(lo(1)), to = hi(0).cwiseMin(hi(1));
  from.x() = hi(0).x(), to.x() = lo(1).x();
  return {0.5 * (from + to), (0.5 * (to - from)).cwiseMax(0.0)};
}

}  // namespace

SceneCollider::SceneCollider(const core::Mesh& part, const std::vector<Eigen::Isometry3d>& poses,
                             const core::GripperSpec& gripper, const BinWalls& walls)
    : SceneCollider(PartModel(part), poses, gripper, walls) {}

SceneCollider::SceneCollider(const PartModel& model, const std::vector<Eigen::Isometry3d>& poses,
                             const core::GripperSpec& gripper, const BinWalls& walls)
    : impl_(new Impl) {
  impl_->part = model.impl_->bvh;
  impl_->tree = model.impl_->tree;
  impl_->poses = poses;
  impl_->walls = walls;
  for (const auto& T : poses) {
    Eigen::AlignedBox3d box;
    for (const auto& v : model.impl_->hull) box.extend(T * v);
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(model.impl_->outside);
    if (!box.isEmpty()) box = Eigen::AlignedBox3d(box.min() - grow, box.max() + grow);
    impl_->world_boxes.push_back(box);
    impl_->part_T_world.push_back(T.inverse());
  }
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(impl_->part, poses[i]));
    impl_->objects.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i + 1)));  // 0 marks the probe
    raw.push_back(impl_->objects.back().get());
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  impl_->solids = make_gripper_solids(gripper);
  impl_->solid_boxes = !gripper.meshes;
  impl_->closing = closing_space(gripper);
}

SceneCollider::~SceneCollider() = default;

namespace {
// world z of the lowest corner of the box centred at world_T_box's origin along its axes, half extents `half`
double box_lowest(const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& half) {
  return world_T_box.translation().z() - world_T_box.linear().row(2).cwiseAbs().dot(half);
}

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
// does the box (world_T_box, half extents h) meet a column's centre line, from the ground to the cell's top? The
// slab test of the segment in the box's frame, over the cells under the box's footprint
bool box_meets_columns(const HeightMap& m, const Eigen::Isometry3d& T, const Eigen::Vector3d& h, int ignore) {
  Eigen::AlignedBox3d world;
  for (const auto& c : corners(T, h)) world.extend(c);
  const int i0 = std::max(0, static_cast<int>(std::floor((world.min().x() - m.origin.x()) / m.cell)));
  const int i1 = std::min(m.nx - 1, static_cast<int>(std::floor((world.max().x() - m.origin.x()) / m.cell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((world.min().y() - m.origin.y()) / m.cell)));
  const int j1 = std::min(m.ny - 1, static_cast<int>(std::floor((world.max().y() - m.origin.y()) / m.cell)));
  const Eigen::Matrix3d Rt = T.linear().transpose();
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      float top = m.top[static_cast<std::size_t>(j) * m.nx + i];
      if (ignore >= 0 && m.owner[static_cast<std::size_t>(j) * m.nx + i] == ignore)
        top = ignore < static_cast<int>(m.owner_floor.size()) ? m.owner_floor[ignore] : 0.0f;
      if (top <= 0 || top < world.min().z()) continue;
      const Eigen::Vector3d base(m.origin.x() + (i + 0.5) * m.cell, m.origin.y() + (j + 0.5) * m.cell, 0.0);
      const Eigen::Vector3d p = Rt * (base - T.translation()), d = Rt * Eigen::Vector3d(0, 0, top);
      double lo = 0, hi = 1;
      for (int k = 0; k < 3 && lo <= hi; ++k) {
        if (std::abs(d[k]) < 1e-12) {
          if (std::abs(p[k]) > h[k]) hi = -1;
          continue;
        }
        double a = (-h[k] - p[k]) / d[k], b = (h[k] - p[k]) / d[k];
        if (a > b) std::swap(a, b);
        lo = std::max(lo, a), hi = std::min(hi, b);
      }
      if (lo <= hi) return true;
    }
  return false;
}

}  // namespace

std::string_view name(Blocker::Kind kind) {
  switch (kind) {
    case Blocker::Kind::kFree: return "free";
    case Blocker::Kind::kGround: return "ground";
    case Blocker::Kind::kWall: return "wall";
    case Blocker::Kind::kUnreachable: return "unreachable";
    case Blocker::Kind::kPart: return "part";
    case Blocker::Kind::kSensed: return "sensed";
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
    case Blocker::Kind::kSensed: return "the sensed cloud";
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
    if (!impl_->walls.present) {  // only the ground: a corner below it exactly when the lowest one is
      if (box_lowest(T, box.half_extent) < 0.0) hit = {Kind::kGround};
    } else {
      for (const auto& c : corners(T, box.half_extent))
        if (!(hit = below(c)).free()) break;
    }
    if (hit.free()) continue;
    if (impl_->solids.vertices[k].empty()) return hit;
    for (const auto& v : impl_->solids.vertices[k])
      if (const Blocker h = below(world_T_gripper * v); !h.free()) return h;
  }
  for (int k = 0; k < 3; ++k)
    if (const int part = impl_->solid_boxes ? box_hit(k, world_T_gripper, ignore) : solid_hit(k, world_T_gripper, ignore); part >= 0)
      return Blocker::of_part(part);
  if (!impl_->height_map.empty())
    for (const core::GripperBox& box : impl_->solids.boxes)
      if (box_meets_columns(impl_->height_map, world_T_gripper * Eigen::Translation3d(box.centre), box.half_extent, ignore))
        return {Kind::kSensed};
  return {};
}

double SceneCollider::lowest_point(const Eigen::Isometry3d& world_T_gripper) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (!impl_->solids.vertices[k].empty()) {
      for (const auto& v : impl_->solids.vertices[k]) lowest = std::min(lowest, (world_T_gripper * v).z());
      continue;
    }
    const core::GripperBox& box = impl_->solids.boxes[k];
    lowest = std::min(lowest, box_lowest(world_T_gripper * Eigen::Translation3d(box.centre), box.half_extent));
  }
  return lowest;
}

// the lowest-numbered part (not `ignore`) that a box meets: the first part whose bounds the box's own bounds
// overlap, and whose triangles it meets
int SceneCollider::box_part(const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& half_extent, int ignore) const {
  const Eigen::Vector3d extent = world_T_box.linear().cwiseAbs() * half_extent;
  const Eigen::AlignedBox3d probe(world_T_box.translation() - extent, world_T_box.translation() + extent);
  for (int i = 0; i < static_cast<int>(impl_->world_boxes.size()); ++i)
    if (i != ignore && impl_->world_boxes[i].intersects(probe) &&
        impl_->tree->meets_box(impl_->part_T_world[i] * world_T_box, half_extent))
      return i;
  return -1;
}

int SceneCollider::box_hit(int k, const Eigen::Isometry3d& world_T_gripper, int ignore) const {
  const core::GripperBox& solid = impl_->solids.boxes[k];
  return box_part(world_T_gripper * Eigen::Translation3d(solid.centre), solid.half_extent, ignore);
}

Blocker SceneCollider::closing_blocker(const Eigen::Isometry3d& world_T_gripper, int ignore) const {
  if ((impl_->closing.half_extent.array() <= 0.0).any()) return {};
  const int part = box_part(world_T_gripper * Eigen::Translation3d(impl_->closing.centre), impl_->closing.half_extent, ignore);
  return part >= 0 ? Blocker::of_part(part) : Blocker{};
}

// a described hand's solid k (its mesh) through FCL's broadphase and mesh-mesh test: the first part found
int SceneCollider::solid_hit(int k, const Eigen::Isometry3d& world_T_gripper, int ignore) const {
  fcl::CollisionObjectd probe(impl_->solids.shapes[k], world_T_gripper * Eigen::Translation3d(impl_->solids.offsets[k]));
  probe.computeAABB();
  Query q{ignore};
  impl_->manager.collide(&probe, &q, on_pair);
  return q.hit;
}

void SceneCollider::set_height_map(HeightMap map) { impl_->height_map = std::move(map); }

HeightMap HeightMap::of_points(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& owners, double cell) {
  HeightMap m;
  m.cell = cell;
  Eigen::AlignedBox2d box;
  for (const auto& p : points)
    if (p.z() > 0) box.extend(p.head<2>());
  if (box.isEmpty()) return m;
  m.origin = box.min();
  m.nx = static_cast<int>(box.sizes().x() / cell) + 1, m.ny = static_cast<int>(box.sizes().y() / cell) + 1;
  m.top.assign(static_cast<std::size_t>(m.nx) * m.ny, 0.0f);
  m.owner.assign(m.top.size(), -1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d& p = points[k];
    if (p.z() <= 0) continue;
    const int i = std::min(m.nx - 1, static_cast<int>((p.x() - m.origin.x()) / cell));
    const int j = std::min(m.ny - 1, static_cast<int>((p.y() - m.origin.y()) / cell));
    const std::size_t c = static_cast<std::size_t>(j) * m.nx + i;
    if (p.z() > m.top[c]) m.top[c] = static_cast<float>(p.z()), m.owner[c] = k < owners.size() ? owners[k] : -1;
  }
  return m;
}

Blocker SceneCollider::part_blocker(int index, const Eigen::Isometry3d& world_T_part) const {
  fcl::CollisionObjectd probe(impl_->part, world_T_part);
  probe.computeAABB();
  Query q{index};
  impl_->manager.collide(&probe, &q, on_pair);
  return of_query(q);
}

namespace {
// every part of the scene whose true mesh the probe intersects, but `ignore`, in increasing order
std::vector<int> parts_hit(fcl::DynamicAABBTreeCollisionManagerd& manager, fcl::CollisionObjectd& probe, int ignore) {
  struct All {
    int ignore;
    std::vector<int> hits;
  } all{ignore, {}};
  probe.computeAABB();
  manager.collide(&probe, &all, [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* q = static_cast<All*>(data);
    const int i = part_hit(a, b, q->ignore);
    if (i >= 0) q->hits.push_back(i);
    return false;
  });
  std::sort(all.hits.begin(), all.hits.end());
  return all.hits;
}
}  // namespace

std::vector<int> SceneCollider::parts_touching(int index) const {
  fcl::CollisionObjectd probe(impl_->part, impl_->poses[index]);
  return parts_hit(impl_->manager, probe, index);
}

Blocker SceneCollider::lift_blocker(int index, double height) const {
  auto moved = [&](double dz) {
    Eigen::Isometry3d T = impl_->poses[index];
    T.translation().z() += dz;
    fcl::CollisionObjectd probe(impl_->part, T);
    return parts_hit(impl_->manager, probe, index);
  };
  const double step = std::min(height, kLiftSweepStep);
  const std::vector<int> beside = moved(-step);
  for (double dz = step;; dz = std::min(height, dz + step)) {
    for (int j : moved(dz))
      if (!std::binary_search(beside.begin(), beside.end(), j)) return Blocker::of_part(j);
    if (dz >= height) return {};
  }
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
