// Picks the widest textured gltf-pbr combination the CPU runs.
#include "shading/textured_lanes.h"

#include "shading/simd_level.h"

namespace valgus::shading {

void gltf_textured_lanes_avx512(const GltfTexturedLanes&);
void gltf_textured_lanes_avx2(const GltfTexturedLanes&);
void gltf_textured_lanes_baseline(const GltfTexturedLanes&);

namespace {

using Copy = void (*)(const GltfTexturedLanes&);

Copy choose() {
  switch (simd_level()) {
    case SimdLevel::avx512: return gltf_textured_lanes_avx512;
    case SimdLevel::avx2: return gltf_textured_lanes_avx2;
    default: return gltf_textured_lanes_baseline;
  }
}

}  // namespace

void gltf_textured_lanes(const GltfTexturedLanes& points) {
  static const Copy copy = choose();
  copy(points);
}

}  // namespace valgus::shading
