#pragma once
// Decoded textures, samplers and material texture references (docs/design.md,
// "Textures" and "Texel formats"). A texture is decoded once, at load, with
// its whole mip chain, so that sampling never allocates: 8-bit images keep
// 8-bit codes (RGBA in 4 bytes a texel, decoded by table as they are read,
// as GL reads SRGB8_ALPHA8 and RGBA8), everything else float texels in
// linear light.
#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace valgus {

// What the stored 8/16-bit codes of an image mean. Colour textures (glTF
// baseColor, emissive; MTL map_Kd, map_Ks, map_Ke) are sRGB-encoded and are
// decoded with the IEC 61966-2-1 curve; data textures (normal,
// metallicRoughness, occlusion) are linear and only scaled to [0, 1]. Alpha is
// linear in both.
enum class TextureEncoding { srgb, linear };

// Wrap modes, as glTF's sampler.wrapS/wrapT codes (OpenGL's enums).
enum class TextureWrap : std::uint32_t {
  repeat = 10497,           // GL_REPEAT
  clamp_to_edge = 33071,    // GL_CLAMP_TO_EDGE
  mirrored_repeat = 33648,  // GL_MIRRORED_REPEAT
};

// Magnification filter, as glTF's sampler.magFilter codes.
enum class MagFilter : std::uint32_t {
  nearest = 9728,  // GL_NEAREST
  linear = 9729,   // GL_LINEAR
};

// Minification filter, as glTF's sampler.minFilter codes. The first word
// filters within a level, the second between levels (OpenGL's meaning).
enum class MinFilter : std::uint32_t {
  nearest = 9728,                 // GL_NEAREST: level 0 only
  linear = 9729,                  // GL_LINEAR: level 0 only
  nearest_mipmap_nearest = 9984,  // nearest texel of the nearest level
  linear_mipmap_nearest = 9985,   // bilinear in the nearest level
  nearest_mipmap_linear = 9986,   // nearest texel in the two nearest levels, blended
  linear_mipmap_linear = 9987,    // trilinear
};

// glTF: "When undefined, a sampler with repeat wrapping and auto filtering
// SHOULD be used"; auto filtering is taken as the Khronos Sample Viewer does:
// linear magnification and trilinear minification.
struct Sampler {
  TextureWrap wrap_s = TextureWrap::repeat;
  TextureWrap wrap_t = TextureWrap::repeat;
  MagFilter mag = MagFilter::linear;
  MinFilter min = MinFilter::linear_mipmap_linear;
};

// How a texture's levels hold their texels (docs/design.md, "Texel formats").
enum class TexelStorage {
  // `texels`: `channels` floats a texel, already decoded (linear light for
  // sRGB colour). 16-bit images, and textures built by hand.
  float32,
  // `rgba8`: one 32-bit word a texel, bytes R, G, B, A from the lowest
  // (grey spread over R, G, B; A = 255 where the image has no alpha), the
  // image's own 8-bit codes at level 0: sRGB-encoded R, G, B for sRGB
  // textures, linear A always.
  rgba8,
};

// One level of the mip chain: width * height texels, row 0 is the image's
// first (top) row, texel (i, j) has its centre at
// uv = ((i + 1/2) / width, (j + 1/2) / height). Only the vector of the
// texture's storage is filled: `texels` row-major, `rgba8` as rgba8_index()
// places them.
struct TextureLevel {
  int width = 0;
  int height = 0;
  std::vector<float> texels;
  std::vector<std::uint32_t> rgba8;
};

// Where texel (i, j) of a width x height level lies in `rgba8`: in blocks of
// 4 x 4 texels, 64 bytes, one cache line each (the blocks row by row, a
// block's texels row by row) where both sizes are multiples of 4, else
// row-major. A bilinear footprint's four texels then share one line in 9
// cases of 16 (never in rows of texels), and a tile's pixels walking the
// texture in any direction stay within fewer lines (docs/design.md, "rgba8
// texels in 4 x 4 blocks").
//
// The index is the sum of a row's part and a column's part, so that a loop
// over a row computes the first once.
constexpr bool rgba8_blocked(int width, int height) { return width % 4 == 0 && height % 4 == 0; }
constexpr std::size_t rgba8_row(int width, int height, int j) {
  if (!rgba8_blocked(width, height)) return std::size_t(j) * std::size_t(width);
  return std::size_t(j >> 2) * std::size_t(width >> 2) * 16 + std::size_t(j & 3) * 4;
}
constexpr std::size_t rgba8_column(bool blocked, int i) {
  return blocked ? std::size_t(i >> 2) * 16 + std::size_t(i & 3) : std::size_t(i);
}
constexpr std::size_t rgba8_index(int width, int height, int i, int j) {
  return rgba8_row(width, height, j) + rgba8_column(rgba8_blocked(width, height), i);
}

struct Texture {
  std::string source;  // file path, or "model.gltf: images[2]", for messages
  int width = 0;       // of level 0
  int height = 0;
  int channels = 0;    // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  // What the file's codes meant. float32 texels are already decoded: linear
  // light for sRGB colour, code / max code for linear data; rgba8 codes are
  // decoded so when they are read.
  TextureEncoding encoding = TextureEncoding::linear;
  TexelStorage storage = TexelStorage::float32;
  // Level 0 is the image; each next level halves both sizes (rounding down,
  // never below 1) down to 1 x 1, built in linear light with a box filter
  // over each texel's footprint (make_texture; rgba8 levels are the float
  // level re-encoded, rounded to the nearest code). Only level 0 when the
  // sampler's minification filter uses no mipmaps.
  std::vector<TextureLevel> levels;
  Sampler sampler;
};

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv.
struct TextureTransform {
  glm::vec2 offset{0, 0};
  float rotation = 0;  // radians, as in the extension
  glm::vec2 scale{1, 1};
};

// A material's use of a texture (glTF textureInfo).
struct TextureRef {
  std::int32_t index = -1;   // into Scene::textures; -1 = no texture
  std::uint32_t texcoord = 0;  // 0 = Mesh::uv0, 1 = Mesh::uv1 (KHR_texture_transform's texCoord already applied)
  float scale = 1;  // normalTexture.scale, or occlusionTexture.strength; 1 otherwise
  TextureTransform transform;
  bool present() const { return index >= 0; }
};

// The texture slots a material can fill, by meaning. glTF fills base_color,
// metallic_roughness, normal, occlusion, emissive; MTL fills base_color
// (map_Kd), specular (map_Ks), normal (norm, map_Bump), emissive (map_Ke).
enum class TextureSlot : std::size_t {
  base_color,          // sRGB RGBA: multiplies k_d / baseColorFactor
  metallic_roughness,  // linear: G = roughness, B = metallic
  normal,              // linear: tangent-space normal, (2c - 1) * (scale, scale, 1)
  occlusion,           // linear: R, strength applies to the ambient term only
  emissive,            // sRGB RGB: multiplies E / emissiveFactor
  specular,            // sRGB RGB: multiplies k_s (MTL map_Ks)
  count,
};

// Per-material texture references, indexed by TextureSlot; what the importers
// return next to each Material (the material module reads them from here).
struct MaterialTextures {
  std::array<TextureRef, static_cast<std::size_t>(TextureSlot::count)> slots{};
  TextureRef& operator[](TextureSlot s) { return slots[static_cast<std::size_t>(s)]; }
  const TextureRef& operator[](TextureSlot s) const { return slots[static_cast<std::size_t>(s)]; }
};

// "baseColor", "metallicRoughness", "normal", "occlusion", "emissive",
// "specular": the slot's name in messages (glTF's words).
const char* texture_slot_name(TextureSlot slot);

// ---- Decoding ---------------------------------------------------------------

// An image's stored codes as the file holds them, before any interpretation:
// width * height * channels samples, row-major from the top row, each of
// `bit_depth` 8 (one byte) or 16 (native-endian std::uint16_t in two bytes).
// Palette images are expanded to RGB(A), grey below 8 bits to 8 bits, a tRNS
// chunk to an alpha channel.
struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 8;
  std::vector<std::uint8_t> samples;
};

// Largest image decoded: sides up to 16384 and at most 2^25 texels (a
// 32-bit-float RGBA level 0 of 512 MiB), checked from the header before any
// texel is allocated.
inline constexpr int kMaxTextureSide = 16384;
inline constexpr std::int64_t kMaxTextureTexels = std::int64_t{1} << 25;

// Decodes a PNG (libpng: 1/2/4/8/16-bit grey, grey+alpha, RGB, RGBA,
// palette) or a baseline/progressive JPEG (libjpeg-turbo: grey or YCbCr),
// recognised by their signatures, from bytes in memory. `name` starts each
// error: throws valgus::Error "name: what" for a corrupt or truncated file,
// an image too large, or any other format (KTX2 is named as such).
DecodedImage decode_image(const std::uint8_t* bytes, std::size_t size, const std::string& name);

// ---- Building ----------------------------------------------------------------

// IEC 61966-2-1 decoding of code / max_code, evaluated in double and rounded
// once to float: the exact formula, no table approximation.
float srgb_code_to_linear(unsigned code, unsigned max_code);

// Level 0 from the codes (sRGB colour decoded to linear light, linear data
// and alpha scaled by 1 / max code), then the mip chain when the sampler
// needs one.
Texture make_texture(const DecodedImage& image, TextureEncoding encoding, const Sampler& sampler,
                     std::string source);

// The level below `level`: max(1, floor(w/2)) x max(1, floor(h/2)). Each new
// texel is the average of the parent texels under its footprint, weighted by
// the area each covers: for even sizes a 2 x 2 box, for an odd size each new
// texel spans 2 + 1/w' parent texels (a 3-texel support with partial end
// weights), so no parent texel is dropped and the mean is kept.
TextureLevel next_mip_level(const TextureLevel& level, int channels);

// ---- Sampling -----------------------------------------------------------------

// Texel (i, j) of a level (indices inside it) as linear RGBA: grey spread
// over RGB, alpha 1 where there is none, 8-bit codes decoded (sRGB by the
// exact formula, linear and alpha as code / 255).
glm::vec4 texel(const Texture& texture, int level, int i, int j);

// A whole level as float32 texels would hold it (`channels` floats a texel,
// decoded as texel() decodes): for readers that need floats of any storage
// (the GL reference uploads valgus's own levels).
std::vector<float> level_texels(const Texture& texture, int level);

// The texel index along one axis for an integer coordinate i (which may lie
// outside [0, size)), as OpenGL 4.6 section 8.14.2 (table 8.20) defines it:
// repeat: i mod size; clamp_to_edge: clamp(i, 0, size - 1); mirrored_repeat:
// (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
int wrap_texel(std::int64_t i, int size, TextureWrap wrap);

// The level of detail, OpenGL 4.6 section 8.14.1: with u = s * width and
// v = t * height (texel units of level 0), the scale factor
//   rho = max( sqrt((du/dx)^2 + (dv/dx)^2), sqrt((du/dy)^2 + (dv/dy)^2) )
// and lambda = log2(rho). duv_dx, duv_dy are the derivatives of the texture
// coordinates (s, t) per pixel along x and y. -infinity when both are zero.
float texture_lod(const Texture& texture, glm::vec2 duv_dx, glm::vec2 duv_dy);

// One filtered texel, at texture coordinates uv (glTF convention, texel
// centres at (i + 1/2) / width) and level of detail lambda, filtered as the
// texture's sampler says (OpenGL 4.6 sections 8.14 - 8.14.3: magnification
// when lambda <= c, c = 0.5 for linear magnification with a
// nearest_mipmap_* minification filter, else 0). Returns linear RGBA: grey
// is spread over RGB, missing alpha is 1. Non-finite uv sample texel 0.
glm::vec4 sample_texture(const Texture& texture, glm::vec2 uv, float lambda);

// What sample_texture reads, apart from the texels: the levels, the texel
// indices (wrapped) and the weights. It depends only on the sizes, the level
// count and the sampler, so maps that agree on those (glTF models' maps
// usually do) and are read at the same uv and lambda share one footprint:
// sample_texture(t, uv, lambda) == sample_footprint(t, texel_footprint(u, uv, lambda))
// for every t with shares_footprint(t, u).
struct TexelFootprint {
  struct Taps {
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0;  // columns and rows (nearest: i1 = i0, j1 = j0)
    float alpha = 0, beta = 0;           // weights of i1 and of j1
  };
  int level[2] = {0, 0};
  float level_weight = 0;  // of level[1]; 0 reads level[0] alone
  int levels = 1;          // 1 or 2
  bool bilinear = false;
  Taps taps[2];
};
TexelFootprint texel_footprint(const Texture& texture, glm::vec2 uv, float lambda);
glm::vec4 sample_footprint(const Texture& texture, const TexelFootprint& footprint);
bool shares_footprint(const Texture& a, const Texture& b);

// KHR_texture_transform: uv' = offset + R * (scale * uv) with
// R = [[cos r, sin r], [-sin r, cos r]] (rows), the extension's
// translation * rotation * scale matrix written out.
glm::vec2 apply_texture_transform(const TextureTransform& transform, glm::vec2 uv);
// The same map's linear part, for derivatives: d(uv') = R * (scale * d(uv)).
// Transform duv_dx and duv_dy with it before texture_lod.
glm::vec2 transform_texture_derivative(const TextureTransform& transform, glm::vec2 duv);

}  // namespace valgus
