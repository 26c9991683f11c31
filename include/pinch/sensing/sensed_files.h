// Files of a sensed pile: the depth image as a PNG for people, the cloud as a binary PLY for point-cloud tools.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pinch/sensing/depth_frame.h"

namespace pinch::sensing {

/// Near (the frame's smallest depth) bright, far dark on the quality colour ramp; missing pixels black. Atomic.
void write_depth_png(const std::string& path, const DepthFrame& frame);

/// binary_little_endian PLY of float x, y, z (world frame, mm), with the frame named in a comment. Atomic.
void write_cloud_ply(const std::string& path, const std::vector<Eigen::Vector3d>& points);

}  // namespace pinch::sensing
