// Reads part meshes (STL ascii/binary, OBJ, PLY, OFF, DAE) through assimp and converts them to millimetres.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::io {

enum class Units { kAuto, kMillimetre, kMetre, kInch };

/// Parses "mm", "m", "in" or "auto"; throws InputError naming `field` otherwise.
Units parse_units(const std::string& text, const std::string& field = "--units");
const char* units_name(Units u);

struct ImportedMesh {
  core::Mesh mesh;               ///< in mm, exact duplicate vertices joined, not yet welded
  Units units = Units::kMillimetre;  ///< the units the file was read in
  bool units_guessed = false;    ///< true when --units auto chose them
  double scale_to_mm = 1.0;
  std::vector<std::string> warnings;
};

/// Loads every triangle of every mesh in the file, node transforms applied. Lines and points are dropped
/// with a warning. Throws core::InputError(path, field, why) for unreadable, empty or non-finite input.
/// Auto units: the largest bounding-box extent E of the raw numbers picks m (E < 1), in (1 <= E < 20) or mm.
/// COLLADA (.dae) files declare their unit, which assimp applies: their units are always the file's own.
ImportedMesh import_mesh(const std::string& path, Units units);

}  // namespace pinch::io
