// The part's "average radius" R of the paper's arc-length rule Δθ = Δφ = Δd / R.
#pragma once
#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"

namespace pinch::geom {

/// Area-weighted mean distance (mm) from the part surface to the skeleton, sampled at triangle centroids: our
/// reading of R as the radius of the part's cross-sections (a radius about the centre of mass cannot give Table II).
double mean_surface_distance(const core::Mesh& mesh, const core::Skeleton& skeleton);

}  // namespace pinch::geom
