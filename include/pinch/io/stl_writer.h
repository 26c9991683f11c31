// Binary STL output for the project's generated parts.
#pragma once
#include <string>

#include "pinch/core/mesh.h"

namespace pinch::io {

/// Writes a binary STL (float32, facet normals by winding) atomically. `header` goes into the 80-byte header.
void write_stl(const std::string& path, const core::Mesh& mesh, const std::string& header);

}  // namespace pinch::io
