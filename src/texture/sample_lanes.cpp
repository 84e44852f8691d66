// Picks the widest lanes sampler the CPU runs (sample_lanes_kernel.h), and
// the scalar path it falls back to.
#include "texture/sample_lanes.h"

#include "shading/simd_level.h"

namespace valgus {

void sample_lanes_avx512(const LanesMap*, int, const TextureTransform&, const UVLanes&);
void sample_lanes_avx2(const LanesMap*, int, const TextureTransform&, const UVLanes&);
void sample_lanes_baseline(const LanesMap*, int, const TextureTransform&, const UVLanes&);

namespace {

using Copy = void (*)(const LanesMap*, int, const TextureTransform&, const UVLanes&);

Copy choose() {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return sample_lanes_avx512;
    case shading::SimdLevel::avx2: return sample_lanes_avx2;
    default: return sample_lanes_baseline;
  }
}

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

bool lanes_readable(const Texture& texture) {
  return texture.storage == TexelStorage::rgba8 && power_of_two(texture.width) && power_of_two(texture.height);
}

void sample_lanes(const LanesMap* maps, int map_count, const TextureTransform& transform, const UVLanes& in) {
  static const Copy copy = choose();
  copy(maps, map_count, transform, in);
}

TexelFootprint transformed_footprint(const Texture& texture, const TextureTransform& transform, glm::vec2 uv,
                                     glm::vec2 duv_dx, glm::vec2 duv_dy) {
  const float lambda = texture_lod(texture, transform_texture_derivative(transform, duv_dx),
                                   transform_texture_derivative(transform, duv_dy));
  return texel_footprint(texture, apply_texture_transform(transform, uv), lambda);
}

namespace detail {

void sample_points(const LanesMap* maps, int map_count, const TextureTransform& transform, const UVLanes& in, int first,
                   int end) {
  for (int i = first; i < end; ++i) {
    const TexelFootprint f = transformed_footprint(*maps[0].texture, transform, {in.u[i], in.v[i]},
                                                   {in.du_dx[i], in.dv_dx[i]}, {in.du_dy[i], in.dv_dy[i]});
    for (int m = 0; m < map_count; ++m) {
      const glm::vec4 value = sample_footprint(*maps[m].texture, f);
      for (int c = 0; c < 4; ++c)
        if (maps[m].channels & (1u << c)) maps[m].out[c][i] = value[c];
    }
  }
}

}  // namespace detail

}  // namespace valgus
