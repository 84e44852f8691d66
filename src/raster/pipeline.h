#pragma once
// The stages before shading, for any view of the scene: the vertex stage
// (parallel over vertices) and triangle setup with binning (parallel over
// chunks of triangles). The Renderer runs them from the camera; a shadow map
// (raster/shadow_maps.h) runs them from a light, so that its depths are the
// rasterizer's own, bit for bit. Runs in the caller's oneTBB arena.
#include "raster/frame.h"
#include "raster/setup.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace valgus::raster {

struct View {
  glm::mat4 view_projection;
  glm::vec3 eye;  // where specular and Gouraud lighting see from
  int width, height;
  // A depth-only view: no lighting and no attributes but the screen
  // position (every object is set up as flat, which reads nothing else).
  bool depth_only;
  const shading::LightVisibility* shadows;  // lights Gouraud vertices; nullptr: none
};

// The camera's view of the scene.
View camera_view(const Scene& scene, const shading::LightVisibility* shadows);

class Pipeline {
 public:
  Frame frame;
  std::vector<SetupChunk> chunks;

  void vertex_stage(const Scene& scene, const View& view);
  void setup_stage(const TileGrid& grid);

 private:
  std::vector<std::vector<std::uint32_t>> vertex_material_;  // per object
  struct VertexWork {
    std::uint32_t object, first, last;
  };
  std::vector<VertexWork> vertex_work_;
};

}  // namespace valgus::raster
