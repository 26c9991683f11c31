// Reads part meshes (STL ascii/binary, OBJ, PLY, OFF, DAE) through assimp and converts them to millimetres.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"

namespace pinch::io {

enum class Units { kAuto, kMillimetre, kMetre, kInch };

/// Parses "mm", "m", "in" or "auto"; throws InputError naming `field` otherwise.
Units parse_units(const std::string& text, const std::string& field = "--units");
const char* units_name(Units u);
/// Millimetres per unit of the file (1 for kAuto, which is resolved before scaling).
double scale_of(Units u);

struct ImportedMesh {
  core::Mesh mesh;               ///< in mm, not yet welded; exact duplicates joined, except in STL files (each corner its own vertex)
  Units units = Units::kMillimetre;  ///< the units the file was read in
  bool units_guessed = false;    ///< true when --units auto chose them
  double scale_to_mm = 1.0;
  std::vector<std::string> warnings;
};

/// Guessed units: a part's largest extent is kMinGuessedExtentMm to kMaxGuessedExtentMm (the largest part a bin
/// of parts holds) and its thinnest section fits in `opening_mm` (the gripper can close on it somewhere). The first
/// of mm, m and in that gives such a part wins; when none does, E < 1 is m, E < kMinGuessedExtentMm is in (but mm for
/// a part of kMinHeldExtentMm or more that fits the opening in mm: an M3 nut, not a 127 mm block), else mm
/// (E: the largest raw extent), so a part too large for any bin keeps its most plausible unit and its true size.
/// `thinnest_raw` is the thinnest section in the file's numbers when known: 0 for an open sheet, whose rim any
/// gripper reaches; negative: unknown, the bounding box's smallest extent stands in for it.
constexpr double kMinGuessedExtentMm = 8.0;
constexpr double kMaxGuessedExtentMm = 1000.0;
constexpr double kMinHeldExtentMm = 2.0;
Units guess_units(const Eigen::Vector3d& raw_extent, double opening_mm, double thinnest_raw = -1.0);

/// Edges of a mesh that only one face uses, corners within 1e-6 of its size taken as one: an open surface has some.
std::size_t count_boundary_edges(const core::Mesh& mesh);

/// Loads every triangle of every mesh in the file, node transforms applied. Lines and points are dropped
/// with a warning. Throws core::InputError(path, field, why) for unreadable, empty or non-finite input.
/// Auto units: guess_units with the gripper's `opening_mm` (the default gripper's by default).
/// COLLADA (.dae) files declare their unit, which assimp applies: their units are always the file's own.
ImportedMesh import_mesh(const std::string& path, Units units, double opening_mm = core::GripperSpec{}.max_opening);

}  // namespace pinch::io
