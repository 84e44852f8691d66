#pragma once
// Merging vertices that sit at exactly the same position, so that faces
// split apart by a file format (assimp splits meshes per material) share
// corners again and computed normals stay smooth across the split.
#include <valgus/mesh.h>

#include <cstdint>
#include <vector>

namespace valgus {

// For each position, the index of the first position equal to it (0 and -0
// are equal): vertices split by a file format map to one id.
std::vector<std::uint32_t> identical_position_ids(const std::vector<glm::vec3>& positions);

// Keeps the first of each set of equal positions (0 and -0 are equal) and
// remaps the triangles. For meshes without normals (they would have to
// agree too); mesh.normals must be empty.
void weld_identical_positions(Mesh& mesh);

}  // namespace valgus
