// Random piles: parts dropped one at a time from seeded random poses and settled by Bullet (paper §IV, Fig. 8 (a)).
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pinch/collide/scene_collider.h"
#include "pinch/core/pile.h"
#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"

namespace pinch::bin_picking {

/// Convex pieces a part has in the physics (each costs the pile's drops hull pairs): neighbours are merged down to
/// kMaxConvexPieces, and beyond that only while a merge does not bridge a gap, up to kMostConvexPieces whatever
/// the merges bridge; and how many cuts of pieces that bridge a concavity are made before the merging.
inline constexpr int kMaxConvexPieces = 8;
inline constexpr int kMostConvexPieces = 12;
inline constexpr int kMaxConcaveCuts = 6;

/// Convex pieces for the physics: the part's surface (vertices and points every 3 mm) split by nearest skeleton
/// segment, segments cut into pieces of at most `max_piece_length` mm, each piece's convex hull. Why: the skeleton
/// already says how the part decomposes into roughly convex limbs, so no general decomposition is needed and bores
/// stay open between limbs. The pieces whose hulls bridge a concavity (where the skeleton leaves a region to a
/// neighbouring limb's piece, as the con-rod's big end crown to the shank) are cut, worst first, at most
/// kMaxConcaveCuts times (concave_split.h). A skeleton of many short segments (a suggested one on a bracket: 35)
/// would give as many hulls, and a pile's contact tests grow with the square of that count, so neighbouring pieces
/// are then merged until at most `max_pieces` are left, and on while a merge adds next to no volume: a straight
/// limb is one hull (merge_adjacent_pieces). A merge whose hull would bridge a gap (twice the cuts' gap) is skipped
/// while at most kMostConvexPieces are left, so a part may keep more than `max_pieces`.
std::vector<std::vector<Eigen::Vector3d>> skeleton_convex_pieces(const core::Mesh& mesh, const core::Skeleton& skeleton,
                                                                 double max_piece_length = 30.0,
                                                                 int max_pieces = kMaxConvexPieces);

/// Merges neighbouring clouds (those whose pieces share an end; `ends` are each cloud's two skeleton ends, mm) until at
/// most `max_pieces` are left, each time the pair whose joint hull adds the least volume beyond their own hulls (so
/// straight runs merge first and corners last), and on below the cap while that joint hull adds at most `free_share`
/// of the two hulls' volume. With a `bridge_gap` (mm), a merge whose joint hull has a face farther than that from both
/// clouds' points is passed over for the next cheapest, and while at most `most_pieces` are left it is not made at
/// all. Ties go to the lowest indices: the result is deterministic.
void merge_adjacent_pieces(std::vector<std::vector<Eigen::Vector3d>>& clouds,
                           const std::vector<std::array<Eigen::Vector3d, 2>>& ends, int max_pieces, double free_share = 0.0,
                           double bridge_gap = 0.0, int most_pieces = 0);

/// What every pile of one part needs of it, built once: the convex pieces' reduced hulls, the part's FCL BVH and
/// the true-mesh penetration gauge. One thread at a time: every scene made from it makes FCL collision objects on
/// its BVH, which rewrite the BVH's local box (an experiment builds one per worker).
/// Keeps a reference to `solid` (mm, part frame, closed), which must outlive it.
class PileModel {
 public:
  PileModel(const core::Mesh& solid, const core::Skeleton& skeleton, const Eigen::Vector3d& centre_of_mass);
  ~PileModel();
  PileModel(const PileModel&) = delete;
  PileModel& operator=(const PileModel&) = delete;
  /// The solid's BVH, for scenes of the pile's parts (the gripper's checks, when the solid is the surface).
  const collide::PartModel& part_model() const;

  struct Impl;
  const std::unique_ptr<Impl> impl_;
};

/// A part's pile model (its solid) and the BVH the gripper is checked against: the part's surface, which is the
/// solid's own BVH unless the part has a separate solid (a wrap). What every verb that rates and picks piles of a
/// part builds once; one thread at a time, as PileModel. Keeps references into `part`, which must outlive it.
class PartPileModels {
 public:
  PartPileModels(const geom::Part& part, const core::Skeleton& skeleton);
  PileModel model;
  const collide::PartModel& surface() const { return own_surface_ ? *own_surface_ : model.part_model(); }

 private:
  std::unique_ptr<collide::PartModel> own_surface_;
};

/// Simulates the pile (Bullet, fixed 1/120 s steps, single-threaded: the same seed gives the same pile). Parts drop
/// one at a time; each settles and is then frozen; a drop that rests with hulls overlapping by over 1 mm, or true
/// meshes by over 1.4 mm, is made again. With `measure`, the pile's max_penetration and touching_pairs are what
/// measure_penetration gives, taken as the parts come to rest (the drop test has most of them already).
core::Pile simulate_pile(const PileModel& model, const core::PileSpec& spec, bool measure = false);
/// The same, building the model for this one pile. `centre_of_mass` is the part's, in the part frame.
core::Pile simulate_pile(const core::Mesh& mesh, const core::Skeleton& skeleton, const Eigen::Vector3d& centre_of_mass,
                         const core::PileSpec& spec);

/// Deepest true-mesh interpenetration (mm) of any two parts, and the number of intersecting pairs.
void measure_penetration(const PileModel& model, core::Pile& pile);
void measure_penetration(const core::Mesh& mesh, core::Pile& pile);

}  // namespace pinch::bin_picking
