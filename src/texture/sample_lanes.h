#pragma once
// Texture maps sampled for many points at once (docs/design.md, "Texture
// sampling in lanes"): what sample_footprint(texel_footprint(...)) gives one
// point, for 8 points per vector (AVX2 and AVX-512 alike), with the texel
// words of every map fetched before any is decoded (gathers, or on AVX2
// scalar loads), so that the cache misses of many points overlap. The same operations in the same order as the scalar path
// (sample_texture.cpp, texture_lod.cpp, texture_transform.cpp), nothing
// fused (-ffp-contract=off), and lambda = log2(rho) by the same std::log2:
// the same bits as the scalar sampler, which stays the reference (the ray
// tracer and the single-pixel paths use it).
#include <valgus/texture.h>

#include <cstddef>

namespace valgus {

// Points' texture coordinates (one UV set, before the transform) and their
// changes to the next pixel along x and y; `count` values each.
struct UVLanes {
  const float *u, *v, *du_dx, *dv_dx, *du_dy, *dv_dy;
  int count;
};

// One map read through a shared footprint: out[c][i] is channel c (R, G, B,
// A) of point i, written for the channels whose bit is set in `channels`
// (bit c; the others are not read), up to round_up_lanes(count) values.
struct LanesMap {
  const Texture* texture;
  unsigned channels;
  float* out[4];
};

// Arrays written whole vectors at a time hold at least this many values.
inline std::size_t round_up_lanes(std::size_t n) { return (n + 15) / 16 * 16; }

// Whether sample_lanes reads this texture: 8-bit texels (rgba8) with
// power-of-two sides, so that every level's s * width is exact in float
// (the scalar path's double product, without doubles). Other textures take
// the scalar path.
bool lanes_readable(const Texture& texture);

// Samples maps[0 .. map_count) at the points: each point's uv and
// derivatives through `transform`, lambda from maps[0]'s size
// (texture_lod), one footprint (texel_footprint of maps[0]) shared by all
// maps, which must be lanes_readable and share_footprint with maps[0].
// A vector of points whose texel coordinates reach 2^22 (far outside the
// texture: floats lose the fraction there) is sampled by the scalar path.
void sample_lanes(const LanesMap* maps, int map_count, const TextureTransform& transform, const UVLanes& in);

// The footprint of one point as sample_lanes computes it: uv and its
// derivatives through the transform, the level of detail of the transformed
// derivatives (OpenGL 4.6 section 8.14.1), then texel_footprint. The scalar
// path's one definition, for the shading code and sample_lanes' fallback.
TexelFootprint transformed_footprint(const Texture& texture, const TextureTransform& transform, glm::vec2 uv,
                                     glm::vec2 duv_dx, glm::vec2 duv_dy);

namespace detail {
// Points [first, end) of `in` by the scalar path (transformed_footprint,
// then sample_footprint of each map): sample_lanes' fallback.
void sample_points(const LanesMap* maps, int map_count, const TextureTransform& transform, const UVLanes& in, int first,
                   int end);
}  // namespace detail

}  // namespace valgus
