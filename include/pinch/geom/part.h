// A loaded part: the welded, outward-wound mesh in mm with its report, file hash and warnings.
#pragma once
#include <string>
#include <vector>

#include "pinch/geom/mesh_report.h"
#include "pinch/io/mesh_import.h"

namespace pinch::geom {

struct Part {
  std::string file;
  std::string sha256;
  io::Units units = io::Units::kMillimetre;
  bool units_guessed = false;
  core::Mesh mesh;
  MeshReport report;
  std::vector<std::string> warnings;  ///< import, weld and topology warnings, one line each
};

/// Imports, welds (1e-7 of the diagonal), flips an inside-out closed mesh, and analyses it.
Part load_part(const std::string& path, io::Units units);

/// The same for a mesh already in memory (tests, the generator).
Part make_part(core::Mesh mesh, std::string name);

}  // namespace pinch::geom
