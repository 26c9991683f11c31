// A perceptual colour map for quality values, and the colours Pinch uses for everything else.
#pragma once
#include <Eigen/Core>

namespace pinch::render {

/// t in [0, 1] to linear-free sRGB in [0, 1]: a ramp in OKLab from deep blue-violet (L 0.35) through teal to
/// yellow (L 0.93), lightness linear in t so equal steps in quality look like equal steps. NaN maps to grey.
Eigen::Vector3f quality_colour(double t);

/// The other colours of a scene, RGBA in [0, 1] (alpha < 1: drawn in the transparent pass).
namespace colours {
inline const Eigen::Vector3f kPart{0.72f, 0.74f, 0.78f};               ///< alpha from the scene's part_alpha
inline const Eigen::Vector4f kSkeletonSegment{0.85f, 0.2f, 0.15f, 1.0f};
inline const Eigen::Vector4f kSkeletonNode{0.55f, 0.05f, 0.05f, 1.0f};
inline const Eigen::Vector4f kGripper{0.3f, 0.5f, 0.9f, 0.35f};        ///< the open gripper, see-through
inline const Eigen::Vector4f kSection{0.9f, 0.45f, 0.0f, 1.0f};        ///< the inspected grasp's cross-section
inline const Eigen::Vector4f kContact{0.1f, 0.8f, 0.2f, 1.0f};
inline const Eigen::Vector4f kContactNormal{0.1f, 0.6f, 0.1f, 1.0f};
inline const Eigen::Vector3f kEliminated{0.85f, 0.45f, 0.4f};          ///< a pile candidate whose grasps all collide
inline const Eigen::Vector3f kNotCandidate{0.7f, 0.7f, 0.72f};
inline const Eigen::Vector4f kGridAxis{0.55f, 0.55f, 0.6f, 1.0f};
inline const Eigen::Vector4f kGridLine{0.82f, 0.82f, 0.85f, 1.0f};
inline const Eigen::Vector4f kGround{0.96f, 0.96f, 0.97f, 1.0f};       ///< under the grid; shows shadows
inline const Eigen::Vector4f kInk{0.15f, 0.15f, 0.2f, 1.0f};           ///< labels and legend text
}  // namespace colours

}  // namespace pinch::render
