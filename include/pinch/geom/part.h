// A loaded part: the welded, repaired, outward-wound mesh in mm with its report, repairs, file hash and warnings.
#pragma once
#include <string>
#include <vector>

#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/mesh_report.h"
#include "pinch/io/mesh_import.h"

namespace pinch::geom {

struct Part {
  std::string file;
  std::string sha256;
  io::Units units = io::Units::kMillimetre;
  bool units_guessed = false;
  core::Mesh mesh;        ///< the real surface, repaired: contacts, collision and drawing use it
  core::Mesh wrap;        ///< the alpha-wrapped stand-in when repair.wrapped, else empty
  MeshReport report;      ///< topology of `mesh`; volume, centre of mass and radii of solid()
  RepairReport repair;
  std::vector<std::string> warnings;  ///< import, repair and topology warnings, one line each

  /// The closed solid: the surface itself, or its wrap when it stayed open or broken. The inside test, mass
  /// properties, the suggested skeleton and the pile's convex pieces use it.
  const core::Mesh& solid() const { return repair.wrapped ? wrap : mesh; }
  bool has_solid() const { return report.closed || repair.wrapped; }
};

struct LoadOptions {
  io::Units units = io::Units::kAuto;
  double opening_mm = core::GripperSpec{}.max_opening;  ///< the gripper's, for guessing the units
  RepairOptions repair;
};

/// Imports, welds (1e-7 of the diagonal), repairs (mesh_repair.h), flips an inside-out closed mesh, and analyses it.
Part load_part(const std::string& path, const LoadOptions& options);
Part load_part(const std::string& path, io::Units units);

/// The same for a mesh already in memory (tests, the generator).
Part make_part(core::Mesh mesh, std::string name, const RepairOptions& repair = {});

}  // namespace pinch::geom
