#pragma once
// What a structure built from a scene's geometry depends on (the ray
// tracer's Embree scene, the rasterizer's shadow maps): each object's mesh
// arrays, by address and length, its transform and material, and which
// materials show their back faces. A renderer keeps the key of what it
// built and rebuilds only when the key differs, so that the frames of an
// animation that moves only the camera reuse what the first one built.
// Addresses, not contents: comparing is O(objects) a frame instead of a pass
// over every vertex; a caller that rewrites a mesh's arrays in place must
// give the renderer a new Scene (or new arrays) for it to notice.
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace valgus {

struct GeometryKey {
  struct Part {
    const void* positions;
    std::size_t vertices;
    const void* triangles;
    std::size_t triangle_count;
    const void* triangle_material;
    glm::mat4 model;
    std::uint32_t material;
    bool operator==(const Part&) const = default;
  };
  std::vector<Part> objects;
  // Per material: bit 0 double-sided (the rasterizer and the ray tracer
  // keep its back faces), bit 1 transmissive (the ray tracer keeps them).
  std::vector<std::uint8_t> sides;

  static GeometryKey of(const Scene& scene) {
    GeometryKey key;
    key.objects.reserve(scene.objects.size());
    for (const Object& o : scene.objects) {
      const Mesh& m = scene.meshes[o.mesh];
      key.objects.push_back({m.positions.data(), m.positions.size(), m.triangles.data(), m.triangles.size(),
                             m.triangle_material.data(), o.model, o.material});
    }
    for (const Material& m : scene.materials)
      key.sides.push_back(static_cast<std::uint8_t>((m.double_sided ? 1 : 0) | (m.transmission > 0 ? 2 : 0)));
    return key;
  }
  bool operator==(const GeometryKey&) const = default;
};

}  // namespace valgus
