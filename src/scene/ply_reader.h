#pragma once
// Our own PLY reader (ASCII and binary, both byte orders). assimp 5.2 is not
// used for PLY: it reads only the first triangle of a `tristrips` element
// (the Igea scan), aborts the process on some truncated ASCII files and
// silently invents data for others.
#include "scene/mesh_file.h"

#include <cstdint>
#include <string>

namespace valgus {

// Reads the `vertex` element (x, y, z; nx, ny, nz when all three exist) and
// the `face` element (polygons split into fans) and/or `tristrips`
// (vertex_indices with -1 restarts, alternating winding). Other elements and
// properties are skipped. Throws valgus::Error "path: ..." for a malformed
// header, more than one vertex element, counts the body's bytes cannot hold
// or whose mesh would need more than `max_memory` bytes, a truncated body,
// bad numbers or out-of-range indices.
MeshFile read_ply(const std::string& path, const std::string& bytes, std::uint64_t max_memory);

}  // namespace valgus
