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
  std::uint32_t vertex_base;  // first vertex in the frame's vertex arrays (grouped by shading mode, see Frame)
  std::uint64_t triangle_base;  // first triangle in the frame's global triangle order
};

// The Gouraud colours of the frame's Gouraud vertices, which the vertex stage
// places after every other object's (Frame): values[i] is frame vertex
// first + i's, so the other objects' vertices take no room here.
struct VertexColors {
  // values holds one colour more than there are vertices (when there are
  // any), so that the last colour too may be read as four floats (the
  // rasterizer's small-triangle batch, GouraudPlanes).
  static constexpr std::uint32_t kSpare = 1;
  std::uint32_t first = 0;
  std::vector<glm::vec3> values;
  bool empty() const { return values.empty(); }
  const glm::vec3& operator[](std::uint32_t vertex) const { return values[vertex - first]; }
  glm::vec3& operator[](std::uint32_t vertex) { return values[vertex - first]; }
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
  bool any_flat = false;  // some object is shaded flat: light_flat_entries has entries to light
  ContourLabels* contour_labels = nullptr;  // set when some map labels its index contours
  int samples = 1;        // multisampling (raster/sample_pattern.h); 1: one sample at the pixel centre
  bool centroid = false;  // multisampling: a partly covered pixel is shaded at its covered samples' mean

  // Vertex stage output, indexed by ObjectFrame::vertex_base + mesh index.
  // The objects' vertices are placed by shading mode, Phong objects' first,
  // then flat, then Gouraud (each group in object order; triangles keep the
  // objects' order), so that each array covers only the vertices of the
  // modes that read it: world_normal the Phong group, world_position the
  // Phong and flat groups (every vertex if the frame is stylised), the
  // colours the Gouraud group. A frame mixing the three modes over many
  // objects (bench many-objects) holds 44 instead of 68 bytes a vertex.
  std::vector<ScreenVertex> screen;
  std::vector<glm::vec3> world_position;  // flat and Phong
  std::vector<glm::vec3> world_normal;    // Phong
  VertexColors color_front;               // Gouraud: lit with n
  VertexColors color_back;                // Gouraud on double-sided materials: lit with -n
  // Object indices in the order of their vertex_base (the vertex groups).
  std::vector<std::uint32_t> objects_by_vertex;
  // With a textured material (in any shading mode): the mesh's UV sets
  // ((0, 0) where it has none), world-space tangents (w = handedness, times
  // the sign of det M) and vertex colours (white where it has none).
  std::vector<glm::vec2> uv0, uv1;
  std::vector<glm::vec4> world_tangent;
  std::vector<glm::vec4> vertex_color;
};

}  // namespace valgus::raster
