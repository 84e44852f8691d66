#pragma once
// Everything one frame computes before rasterization, in the order the
// pipeline produces it: per-vertex results of the vertex stage, per-object
// and per-material constants. Rebuilt from the scene every frame; only the
// vectors' capacity survives from one frame to the next.
#include "raster/raster_triangle.h"
#include "shading/light.h"
#include "shading/reflection.h"
#include "shading/visibility.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace valgus::raster {

class ContourLabels;

struct MaterialFrame {
  shading::SurfaceTerms terms;
  ReflectionModel model;
  bool double_sided;
  const NprStyle* npr;  // nullptr: no non-photorealistic model or art
  // With any texture map, Phong-mode pixels of this material are shaded one
  // by one by textured_pixel.h (decided per batch, never per pixel).
  const Material* material = nullptr;
  bool textured = false;
  glm::vec3 ambient_term{0};  // k_a A, the part of terms.base that occlusion scales
  // Not opaque: the rasterizer alpha-tests (mask) or defers (blend) its
  // triangles (alpha_pass.h); such a material is also `textured`, since its
  // alpha is read per pixel.
  AlphaMode alpha = AlphaMode::opaque;
};

struct ObjectFrame {
  const Mesh* mesh;
  glm::mat4 model;
  glm::mat4 mvp;  // projection * view * model
  ShadingMode shading;
  std::uint32_t material;     // used when the mesh has no per-triangle materials
  std::uint32_t vertex_base;  // first vertex in the frame's vertex arrays
  std::uint64_t triangle_base;  // first triangle in the frame's global triangle order
};

struct Frame {
  int width = 0, height = 0;
  glm::mat4 view_projection{1};
  glm::vec3 eye{0};
  glm::vec3 background{0};
  std::vector<shading::PreparedLight> lights;
  const shading::LightVisibility* shadows = nullptr;  // null: every light reaches every point
  std::vector<MaterialFrame> materials;
  const std::vector<Texture>* textures = nullptr;
  std::vector<ObjectFrame> objects;
  std::uint64_t triangle_count = 0;
  bool stylised = false;  // some material has art or contours: stylise_tile runs
  ContourLabels* contour_labels = nullptr;  // set when some map labels its index contours
  int samples = 1;        // multisampling (raster/sample_pattern.h); 1: one sample at the pixel centre
  bool centroid = false;  // multisampling: a partly covered pixel is shaded at its covered samples' mean

  // Vertex stage output, indexed by ObjectFrame::vertex_base + mesh index.
  // Each array exists only if some object's shading mode reads it (empty
  // otherwise), which keeps a Gouraud-only frame to 32 bytes per vertex.
  std::vector<ScreenVertex> screen;
  std::vector<glm::vec3> world_position;  // flat and Phong
  std::vector<glm::vec3> world_normal;    // Phong
  std::vector<glm::vec3> color_front;     // Gouraud: lit with n
  std::vector<glm::vec3> color_back;      // Gouraud on double-sided materials: lit with -n
  // With a textured material (in any shading mode): the mesh's UV sets
  // ((0, 0) where it has none), world-space tangents (w = handedness, times
  // the sign of det M) and vertex colours (white where it has none).
  std::vector<glm::vec2> uv0, uv1;
  std::vector<glm::vec4> world_tangent;
  std::vector<glm::vec4> vertex_color;
};

}  // namespace valgus::raster
