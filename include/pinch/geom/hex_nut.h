// The project's own small part: a hex nut, as CAD would model it (a hexagonal prism with a round bore).
#pragma once
#include "pinch/core/mesh.h"

namespace pinch::geom {

/// Dimensions in mm; the defaults are an ISO 4032 M6 nut (10 mm across flats, 11.5 mm across corners, 5.2 mm thick).
/// Part frame: bore axis along z through the origin, mid-plane z = 0, a pair of flats normal to y.
struct HexNutSpec {
  double across_flats = 10.0;
  double thickness = 5.2;
  double bore = 5.0;          ///< bore diameter (the thread's minor diameter)
  int bore_segments = 24;     ///< polygon sides of the bore, a multiple of 6
};

/// A closed, outward-wound, manifold mesh of the nut.
core::Mesh make_hex_nut_mesh(const HexNutSpec& spec = {});

}  // namespace pinch::geom
