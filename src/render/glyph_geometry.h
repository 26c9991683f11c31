// The T glyph's shape (paper Fig. 6) and the boxes scenes are built of: one place to change how a grasp is drawn.
#pragma once
#include <Eigen/Geometry>

#include "pinch/core/gripper.h"
#include "pinch/render/draw_list.h"

namespace pinch::render {

/// A grasp's glyph: the bar along the pinching direction x through the grasp point, the stem back along -a (-z of
/// the gripper frame), both `length` long; `t` in [0, 1] is the grasp's measure over the shown set's largest.
struct TGlyph {
  static constexpr double kShortest = 0.25;  ///< the length of a glyph of measure 0, as a share of the best one's
  static constexpr double kWidthShare = 0.1;  ///< a solid glyph's stem width, as a share of its length
  static constexpr double kThinnest = 0.5;    ///< mm at full scale: solid stems never get thinner than this
  /// The cross-bar (its length and width as shares of the stem's) is thicker than the stem, so that a T reads as a T
  /// among many at the default zoom.
  static constexpr double kBarLength = 1.0, kBarWidth = 1.6;
  /// Length (mm) of a glyph of measure t, for the scene's glyph size and the part's size factor k (scene.h).
  static double length(double t, double glyph_size, double k) { return glyph_size * k * (kShortest + (1.0 - kShortest) * t); }
  static double width(double length, double k) { return std::max(kThinnest * k, length * kWidthShare); }
};

/// A T glyph at `pose` (gripper frame in the world) as two lines (4 points) or as two solid bars of the unit cube.
void add_glyph_lines(LineBatch& lines, const Eigen::Isometry3d& pose, double length, const Eigen::Vector4f& colour);
void add_glyph_bars(MeshBatch& cubes, const Eigen::Isometry3d& pose, double length, double width, const Eigen::Vector4f& colour);

/// A box from `from` to `to` of square cross-section `width`, as a pose of the unit cube.
Eigen::Matrix4f bar(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width);
/// `box` of a gripper solid at `T`, as an instance of the unit cube.
void add_box(MeshBatch& cubes, const Eigen::Isometry3d& T, const core::GripperBox& box, const Eigen::Vector4f& colour);
Eigen::Matrix4f to_matrix(const Eigen::Isometry3d& T, double scale = 1.0);

}  // namespace pinch::render
