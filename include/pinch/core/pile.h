// A random pile of identical parts: how it was made and where each part came to rest (world frame, z up, mm).
#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace pinch::core {

struct BinWalls {
  bool present = false;
  double half_width = 150.0;  ///< inner half size in x and y, mm, centred on the world origin
  double height = 100.0;      ///< mm above the ground
};

/// The most parts a pile may have: the command line, the studio and the pile reader share it.
inline constexpr int kMaxPileParts = 500;

struct PileSpec {
  int count = 25;                ///< parts in the pile
  unsigned seed = 1;
  double drop_radius = 50.0;     ///< mm: drop centres uniform in a disc of this radius about the world origin
  double drop_clearance = 60.0;  ///< mm: each part starts this far above the current top of the pile
  BinWalls walls;                ///< optional bin; off by default (the paper's piles lie on a ground plane)
};

/// The world frame: z up, ground plane z = 0, mm.
struct Pile {
  std::string part_file, part_sha256;
  PileSpec spec;
  std::vector<Eigen::Isometry3d> poses;  ///< world_T_part of each part, in the order of addition
  double max_penetration = 0.0;          ///< mm, deepest vertex of one part inside another (true meshes)
  int touching_pairs = 0;                ///< pairs of parts whose true meshes intersect (contact or penetration)
  int redrops = 0;                       ///< drops thrown away because the part came to rest overlapping the pile
};

/// A rated pile as a scene shows it, computed before rendering (the renderer does not evaluate piles): per part in
/// pile order, 0 (not a candidate), -1 (a candidate whose grasps all collide) or k > 0 (the k-th valid picking
/// option); and the open gripper at the first option's best grasp, world frame.
struct PileOptions {
  std::vector<int> rank;
  std::optional<Eigen::Isometry3d> first_gripper;
};

}  // namespace pinch::core
