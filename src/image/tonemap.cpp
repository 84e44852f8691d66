// Tone-mapping operators. Each takes and returns linear sRGB (Rec. 709
// primaries); the sRGB transfer curve is applied afterwards by the writer.
#include <valgus/tonemap.h>

#include <valgus/error.h>

#include <algorithm>
#include <cmath>

namespace valgus {
namespace {

// Stephen Hill's fit (BakingLab, 2016): sRGB -> ACES AP1-like input
// matrix (with the RRT's saturation folded in), the RRT + ODT rational fit,
// and back. Rows as published; glm is column-major, hence the transpose.
glm::vec3 aces_hill(const glm::vec3& c) {
  const glm::mat3 input = glm::transpose(glm::mat3(0.59719f, 0.35458f, 0.04823f,  //
                                                   0.07600f, 0.90834f, 0.01566f,  //
                                                   0.02840f, 0.13383f, 0.83777f));
  const glm::mat3 output = glm::transpose(glm::mat3(1.60475f, -0.53108f, -0.07367f,  //
                                                    -0.10208f, 1.10813f, -0.00605f,  //
                                                    -0.00327f, -0.07276f, 1.07602f));
  const glm::vec3 v = input * c;
  const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
  const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
  return glm::clamp(output * (a / b), 0.0f, 1.0f);
}

// AgX with Wrensch's sixth-order fit of the default contrast curve
// ("Minimal AgX implementation", 2023): inset matrix, log2 encoding over
// [-12.47393, 4.026069] EV, the curve, outset (its inverse), and the
// display's 2.2 power back to linear for our sRGB writer.
glm::vec3 agx(const glm::vec3& c) {
  const glm::mat3 inset(0.842479062253094f, 0.0423282422610123f, 0.0423756549057051f,  // columns
                        0.0784335999999992f, 0.878468636469772f, 0.0784336f,          //
                        0.0792237451477643f, 0.0791661274605434f, 0.879142973793104f);
  const glm::mat3 outset(1.19687900512017f, -0.0528968517574562f, -0.0529716355144438f,
                         -0.0980208811401368f, 1.15190312990417f, -0.0980434501171241f,
                         -0.0990297440797205f, -0.0989611768448433f, 1.15107367264116f);
  constexpr float kMinEv = -12.47393f, kMaxEv = 4.026069f;
  glm::vec3 x = inset * c;
  for (int i = 0; i < 3; ++i) {
    const float ev = std::log2(std::max(x[i], 1e-10f));
    x[i] = std::clamp((ev - kMinEv) / (kMaxEv - kMinEv), 0.0f, 1.0f);
  }
  const glm::vec3 x2 = x * x, x4 = x2 * x2;
  glm::vec3 y = 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x -
                0.00232f;
  y = outset * y;
  return glm::pow(glm::clamp(y, 0.0f, 1.0f), glm::vec3(2.2f));
}

// Khronos PBR Neutral (Khronos 3D Commerce, 2024): a toe below 0.08 keeps
// darks, colours whose peak stays under 0.76 pass unchanged, brighter ones
// are compressed towards 1 and desaturated towards white.
glm::vec3 khronos_neutral(glm::vec3 c) {
  constexpr float kStart = 0.8f - 0.04f, kDesaturation = 0.15f;
  const float x = std::min({c.x, c.y, c.z});
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  c -= offset;
  const float peak = std::max({c.x, c.y, c.z});
  if (peak < kStart) return c;
  const float d = 1.0f - kStart;
  const float new_peak = 1.0f - d * d / (peak + d - kStart);
  c *= new_peak / peak;
  const float g = 1.0f - 1.0f / (kDesaturation * (peak - new_peak) + 1.0f);
  return glm::mix(c, glm::vec3(new_peak), g);
}

}  // namespace

Tonemap tonemap_by_name(const std::string& name) {
  if (name == "none") return Tonemap::none;
  if (name == "aces") return Tonemap::aces;
  if (name == "agx") return Tonemap::agx;
  if (name == "khronos-neutral") return Tonemap::khronos_neutral;
  throw Error("unknown tone mapping \"" + name + "\" (expected one of: none, aces, agx, khronos-neutral)");
}

glm::vec3 tonemap(const glm::vec3& linear, Tonemap op, float exposure_ev) {
  const glm::vec3 c = glm::max(linear, glm::vec3(0.0f)) * std::exp2(exposure_ev);
  switch (op) {
    case Tonemap::none: return c;
    case Tonemap::aces: return aces_hill(c);
    case Tonemap::agx: return agx(c);
    case Tonemap::khronos_neutral: return khronos_neutral(c);
  }
  return c;
}

void tonemap_image(Image& image, Tonemap op, float exposure_ev) {
  for (glm::vec3& p : image.pixels) p = tonemap(p, op, exposure_ev);
}

}  // namespace valgus
