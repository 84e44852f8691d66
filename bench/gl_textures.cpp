#include "gl_textures.h"

#include <valgus/error.h>
#include <valgus/image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace valgus::bench {

namespace {

struct Format {
  GLint internal;
  GLenum external;
  std::array<GLint, 4> swizzle;
};

constexpr std::array<GLint, 4> kGrey{GL_RED, GL_RED, GL_RED, GL_ONE}, kGreyAlpha{GL_RED, GL_RED, GL_RED, GL_GREEN},
    kRgb{GL_RED, GL_GREEN, GL_BLUE, GL_ONE}, kRgba{GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};

Format half_format(int channels) {
  switch (channels) {
    case 1: return {GL_R16F, GL_RED, kGrey};
    case 2: return {GL_RG16F, GL_RG, kGreyAlpha};
    case 3: return {GL_RGB16F, GL_RGB, kRgb};
    case 4: return {GL_RGBA16F, GL_RGBA, kRgba};
  }
  throw Error("texture with " + std::to_string(channels) + " channels");
}

// 8-bit: core GL has no one- or two-channel sRGB format, so grey colour
// maps are spread to RGB(A) codes before the upload.
int unorm8_channels(const Texture& t) {
  return t.encoding == TextureEncoding::srgb && t.channels < 3 ? t.channels + 2 : t.channels;
}

Format unorm8_format(const Texture& t) {
  if (t.encoding == TextureEncoding::srgb)
    return unorm8_channels(t) == 3 ? Format{GL_SRGB8, GL_RGB, kRgb} : Format{GL_SRGB8_ALPHA8, GL_RGBA, kRgba};
  switch (t.channels) {
    case 1: return {GL_R8, GL_RED, kGrey};
    case 2: return {GL_RG8, GL_RG, kGreyAlpha};
    case 3: return {GL_RGB8, GL_RGB, kRgb};
    case 4: return {GL_RGBA8, GL_RGBA, kRgba};
  }
  throw Error(t.source + ": texture with " + std::to_string(t.channels) + " channels");
}

// A level's float texels (level_texels) as 8-bit codes: sRGB colour encoded
// exactly (srgb_encode_8bit), alpha and data as round(255 v); valgus's own
// 8-bit levels (rgba8) come back as the codes they hold.
std::vector<std::uint8_t> unorm8_codes(const Texture& t, const TextureLevel& level, const std::vector<float>& values) {
  const int in = t.channels, out = unorm8_channels(t);
  const bool srgb = t.encoding == TextureEncoding::srgb, has_alpha = in == 2 || in == 4;
  auto linear_code = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  const std::size_t texels = std::size_t(level.width) * level.height;
  std::vector<std::uint8_t> codes(texels * out);
  for (std::size_t i = 0; i < texels; ++i) {
    const float* src = &values[i * in];
    std::uint8_t* dst = &codes[i * out];
    const int colour = has_alpha ? in - 1 : in;
    for (int c = 0; c < out - (has_alpha ? 1 : 0); ++c) {
      const float v = src[std::min(c, colour - 1)];  // grey spread over RGB
      dst[c] = srgb ? srgb_encode_8bit(v) : linear_code(v);
    }
    if (has_alpha) dst[out - 1] = linear_code(src[in - 1]);
  }
  return codes;
}

}  // namespace

GlTextures::GlTextures(const Scene& scene, TexelFormat format) {
  ids_.resize(scene.textures.size());
  if (ids_.empty()) return;
  glGenTextures(static_cast<GLsizei>(ids_.size()), ids_.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // 8-bit rows of any width
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    const Texture& texture = scene.textures[i];
    if (texture.levels.empty()) throw Error(texture.source + ": a texture without texels");
    const bool half = format == TexelFormat::half;
    const Format f = half ? half_format(texture.channels) : unorm8_format(texture);
    glBindTexture(GL_TEXTURE_2D, ids_[i]);
    // valgus's row 0 is the image's top row, at v = 0 (glTF's convention);
    // GL's row 0 is at t = 0, so uploading rows in order samples alike.
    for (std::size_t k = 0; k < texture.levels.size(); ++k) {
      const TextureLevel& level = texture.levels[k];
      const auto lod = static_cast<GLint>(k);
      const std::vector<float> texels = level_texels(texture, static_cast<int>(k));
      if (half) {
        glTexImage2D(GL_TEXTURE_2D, lod, f.internal, level.width, level.height, 0, f.external, GL_FLOAT,
                     texels.data());
      } else {
        const std::vector<std::uint8_t> codes = unorm8_codes(texture, level, texels);
        glTexImage2D(GL_TEXTURE_2D, lod, f.internal, level.width, level.height, 0, f.external, GL_UNSIGNED_BYTE,
                     codes.data());
      }
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(texture.levels.size()) - 1);
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, f.swizzle.data());
    const Sampler& s = texture.sampler;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(s.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(s.wrap_t));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(s.mag));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(s.min));
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  if (glGetError() != GL_NO_ERROR) throw Error("OpenGL: uploading the textures failed (out of memory?)");
}

GlTextures::~GlTextures() {
  if (!ids_.empty()) glDeleteTextures(static_cast<GLsizei>(ids_.size()), ids_.data());
}

void GlTextures::bind(int unit, std::size_t index) const {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, ids_.at(index));
}

}  // namespace valgus::bench
