// T glyphs and unit-cube boxes (glyph_geometry.h).
#include "glyph_geometry.h"

namespace pinch::render {

void add_glyph_lines(LineBatch& lines, const Eigen::Isometry3d& pose, double length, const Eigen::Vector4f& colour) {
  const Eigen::Vector3d p = pose.translation(), x = pose.linear().col(0), z = pose.linear().col(2);
  const double half_bar = TGlyph::kBarLength * length / 2;
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(p - x * half_bar), Eigen::Vector3d(p + x * half_bar),
                                   Eigen::Vector3d(p - z * length), p})
    lines.points.push_back(q.cast<float>());
  lines.colours.insert(lines.colours.end(), 4, colour);
}

void add_glyph_bars(MeshBatch& cubes, const Eigen::Isometry3d& pose, double length, double width, const Eigen::Vector4f& colour) {
  const Eigen::Vector3d p = pose.translation(), x = pose.linear().col(0), z = pose.linear().col(2);
  const double half_bar = TGlyph::kBarLength * length / 2;
  cubes.instance_poses.push_back(bar(p - x * half_bar, p + x * half_bar, width * TGlyph::kBarWidth));
  cubes.instance_colours.push_back(colour);
  cubes.instance_poses.push_back(bar(p - z * length, p, width));
  cubes.instance_colours.push_back(colour);
}

Eigen::Matrix4f bar(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double width) {
  const Eigen::Vector3d axis = to - from;
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = (std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(z).normalized();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x * width;
  m.block<3, 1>(0, 1) = z.cross(x) * width;
  m.block<3, 1>(0, 2) = axis;
  m.block<3, 1>(0, 3) = (from + to) / 2;
  return m.cast<float>();
}

void add_box(MeshBatch& cubes, const Eigen::Isometry3d& T, const core::GripperBox& box, const Eigen::Vector4f& colour) {
  Eigen::Isometry3d B = T * Eigen::Translation3d(box.centre);
  Eigen::Matrix4d m = B.matrix();
  for (int k = 0; k < 3; ++k) m.block<3, 1>(0, k) *= 2 * box.half_extent[k];
  cubes.instance_poses.push_back(m.cast<float>());
  cubes.instance_colours.push_back(colour);
}

Eigen::Matrix4f to_matrix(const Eigen::Isometry3d& T, double scale) {
  Eigen::Matrix4d m = T.matrix();
  m.block<3, 3>(0, 0) *= scale;
  return m.cast<float>();
}

}  // namespace pinch::render
