// The wire-frame skeleton S_p: nodes and straight segments s_i drawn inside the part (paper Fig. 3).
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace pinch::core {

struct Skeleton {
  std::vector<Eigen::Vector3d> nodes;        ///< mm, part frame
  std::vector<std::array<int, 2>> segments;  ///< s_i = (node a, node b), sampled from a towards b
  std::string part_file;                     ///< the part it was drawn on, as written in the file
  std::string part_sha256;                   ///< content hash of that part file (hex), empty if unknown

  double length(int i) const { return (nodes[segments[i][1]] - nodes[segments[i][0]]).norm(); }  ///< L_i, mm
  double total_length() const;
};

/// Distance in mm from point x to the nearest point of any segment.
double distance_to_skeleton(const Skeleton& s, const Eigen::Vector3d& x);

}  // namespace pinch::core
