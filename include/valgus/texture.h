#pragma once
// Decoded textures, samplers and material texture references (docs/design.md,
// "Textures"). A texture is decoded once, at load, into float texels in linear
// light with its whole mip chain, so that sampling never converts or allocates.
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

// One level of the mip chain: width * height texels of `channels` floats,
// row-major, row 0 is the image's first (top) row, texel (i, j) has its centre
// at uv = ((i + 1/2) / width, (j + 1/2) / height).
struct TextureLevel {
  int width = 0;
  int height = 0;
  std::vector<float> texels;
};

struct Texture {
  std::string source;  // file path, or "model.gltf: images[2]", for messages
  int width = 0;       // of level 0
  int height = 0;
  int channels = 0;    // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  // What the file's codes meant. The texels below are already decoded: linear
  // light for sRGB colour, code / max code for linear data.
  TextureEncoding encoding = TextureEncoding::linear;
  // Level 0 is the image; each next level halves both sizes (rounding down,
  // never below 1) down to 1 x 1. Built in linear light with a 2 x 2 box filter.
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

}  // namespace valgus
