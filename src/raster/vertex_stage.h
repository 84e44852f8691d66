#pragma once
// Vertex processing: object -> world -> clip space, and Gouraud's per-vertex
// lighting.
#include "raster/frame.h"
#include "raster/pipeline.h"

#include <valgus/scene.h>

namespace valgus::raster {

// Builds the frame's constants (lights, materials, objects) for `view` and
// sizes its vertex arrays.
void prepare_frame(const Scene& scene, const View& view, Frame& frame);

// Transforms and lights vertices [first, last) of object `o`.
// vertex_material: each vertex's material, for meshes with per-triangle
// materials (empty otherwise).
void process_vertices(Frame& frame, const ObjectFrame& o, std::uint32_t first, std::uint32_t last,
                      const std::vector<std::uint32_t>& vertex_material);

}  // namespace valgus::raster
