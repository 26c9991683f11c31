// What a PileModel holds (pile.h), for the pile and pick simulations that build Bullet bodies from it.
#pragma once
#include <LinearMath/btVector3.h>

#include <vector>

#include "penetration_gauge.h"
#include "pinch/bin_picking/pile.h"

namespace pinch::bin_picking {

struct PileModel::Impl {
  const core::Mesh& solid;
  Eigen::Vector3d centre_of_mass;
  double part_radius = 0.0;                      // mm: half the bounding-box diagonal
  double volume = 0.0;                           // mm³ of the solid, by signed tetrahedra (a pick's mass)
  std::vector<std::vector<btVector3>> hulls;     // each convex piece's reduced hull, m, body frame (at the COM)
  collide::PartModel part;
  PenetrationGauge gauge;
  Impl(const core::Mesh& m, const Eigen::Vector3d& com) : solid(m), centre_of_mass(com), part(m), gauge(m) {}
};

}  // namespace pinch::bin_picking
