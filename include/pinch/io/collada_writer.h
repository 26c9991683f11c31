// COLLADA 1.4.1 output with a declared unit, for the project's generated test parts.
#pragma once
#include <string>

#include "pinch/core/mesh.h"

namespace pinch::io {

/// Writes `mesh` (numbers in the unit named) as one COLLADA geometry, atomically. `unit_name` is e.g. "inch" and
/// `metres_per_unit` its length in metres (0.0254): the <asset><unit> tag that readers scale by.
void write_collada(const std::string& path, const core::Mesh& mesh, const std::string& unit_name, double metres_per_unit);

}  // namespace pinch::io
