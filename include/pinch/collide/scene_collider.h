// Collision of the open gripper with a pile: all parts as FCL BVHs behind a dynamic AABB-tree broadphase, plus
// the ground plane z = 0 and optional bin walls.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"
#include "pinch/core/pile.h"

namespace pinch::collide {

/// What blocks a gripper pose (or a moved part) in a pile: nothing, the ground, a bin wall, a direction out of the
/// robot's reach (the online stage's reach cone), a part of the pile, or (on a sensed pile) the camera's points
/// that no estimated part explains.
struct Blocker {
  enum class Kind : std::uint8_t { kFree, kGround, kWall, kUnreachable, kPart, kSensed };
  Kind kind = Kind::kFree;
  int part = -1;  ///< with Kind::kPart: the part's index in the pile's order of addition
  static Blocker of_part(int index) { return {Kind::kPart, index}; }
  bool free() const { return kind == Kind::kFree; }
  bool operator==(const Blocker&) const = default;
};
/// "free", "ground", "wall", "unreachable", "part" or "sensed" (the names the JSON outputs use).
std::string_view name(Blocker::Kind kind);
/// For messages: "nothing", "the ground", "a bin wall", "a direction out of reach" or "part N".
std::string describe(const Blocker& b);

using core::BinWalls;

/// A part mesh as FCL's bounding-volume hierarchy, built once and shared by every scene of that part made on one
/// thread (FCL's collision objects rewrite the BVH's local box as they are made).
class PartModel {
 public:
  explicit PartModel(const core::Mesh& part);
  ~PartModel();
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

/// Columns from the ground up to the highest point in each cell of a square grid (world x-y, mm): what a depth
/// camera sees, with everything beneath a seen surface taken as solid. Each cell's top belongs to a part of the
/// scene (its index) or to nothing known (-1); a query ignoring part i lowers the columns i tops to i's floor:
/// what lies under a part seen from above is unknown, so the space below its lowest point stays solid.
struct HeightMap {
  double cell = 2.0;  ///< mm
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< the corner of cell (0, 0)
  int nx = 0, ny = 0;
  std::vector<float> top;  ///< mm per cell, row-major in x; 0: empty
  std::vector<int> owner;  ///< per cell: the part whose point is the top, -1 for none
  std::vector<float> owner_floor;  ///< per part: its lowest point's z (mm); absent: its own columns are ignored
  /// The grid over the points' x-y extent, each cell at its highest point's z and that point's owner (points at or
  /// below z = 0 add nothing).
  static HeightMap of_points(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& owners, double cell);
  bool empty() const { return top.empty(); }
};

inline constexpr double kLiftSweepStep = 5.0;  ///< mm between the lift check's tests (a neighbour thinner than that can fall between two)

class SceneCollider {
 public:
  /// As below, with the part's BVH built once elsewhere (a pile that is measured after every drop).
  SceneCollider(const PartModel& part, const std::vector<Eigen::Isometry3d>& world_T_parts, const core::GripperSpec& gripper,
                const BinWalls& walls = {});
  /// Every part is the same mesh at its own world pose (mm). Built once per pile; queries are const.
  SceneCollider(const core::Mesh& part, const std::vector<Eigen::Isometry3d>& world_T_parts, const core::GripperSpec& gripper,
                const BinWalls& walls = {});
  ~SceneCollider();
  /// Adds sensed obstacles: blocker() then also tests the gripper's boxes against the columns' centre lines
  /// (Kind::kSensed, after the parts). part_blocker and the part queries do not see them.
  void set_height_map(HeightMap map);

  /// The first obstacle the fully opened gripper at world_T_gripper hits, ignoring part `ignore` (the one being
  /// grasped); never Kind::kUnreachable. Solid by solid (finger 1, finger 2, palm); of the parts one solid meets,
  /// the box gripper's names the lowest-numbered, a described hand's the first FCL's broadphase finds.
  Blocker blocker(const Eigen::Isometry3d& world_T_gripper, int ignore) const;

  /// The first other part (lowest-numbered) in the space the fingers sweep as they close from fully open: between
  /// their inner faces, as long and as wide as both reach. The grasped part lies there; another part there stops a
  /// finger short of it or is squeezed with it, which the open gripper's test cannot see.
  Blocker closing_blocker(const Eigen::Isometry3d& world_T_gripper, int ignore) const;

  /// World z (mm) of the fully opened gripper's lowest point at world_T_gripper: a box solid's lowest corner, a
  /// described hand's lowest mesh vertex. Below 0 the ground blocks it.
  double lowest_point(const Eigen::Isometry3d& world_T_gripper) const;

  /// The same for a moved copy of part `index`: does it hit any other part? (lift_blocker is the online stage's
  /// buried test.)
  Blocker part_blocker(int index, const Eigen::Isometry3d& world_T_part) const;

  /// The first other part (lowest-numbered) in the way of part `index` lifted straight up by `height` (mm): moved
  /// up by every kLiftSweepStep to that height it hits the neighbour, moved one step down it does not. A neighbour
  /// hit both ways lies beside it, in touch or interpenetrating as the physics left them, and rubs along it rather
  /// than holding it down.
  Blocker lift_blocker(int index, double height) const;

  /// Every other part whose true mesh intersects part `index` where it lies, in increasing order.
  std::vector<int> parts_touching(int index) const;

  /// Every pair (triangle of part a, triangle of part b) whose true meshes intersect where the parts lie, found by
  /// FCL's BVH traversal; sorted, so the order does not depend on the traversal.
  std::vector<std::array<int, 2>> intersecting_triangles(int a, int b) const;

 private:
  int box_part(const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& half_extent, int ignore) const;
  int box_hit(int solid, const Eigen::Isometry3d& world_T_gripper, int ignore) const;
  int solid_hit(int solid, const Eigen::Isometry3d& world_T_gripper, int ignore) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pinch::collide
