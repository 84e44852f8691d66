#include "shading/tonal_art_map.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace valgus::shading {
namespace {

// A stroke in texture space [0, 1)^2 (wrapping): from (x, y), direction
// (dx, dy) unit, length len; drawn one texel wide at every level.
struct Stroke {
  float x, y, dx, dy, len;
};

// Calls f(index, coverage) for the texels the stroke covers in an n x n
// image: coverage = clamp(1 - distance to the segment, 0, 1) in texels
// (a one-texel-wide line with one texel of box-filter fall-off).
template <typename F>
void for_stroke_texels(const Stroke& s, int n, F&& f) {
  const float x0 = s.x * float(n), y0 = s.y * float(n), len = s.len * float(n);
  const float x1 = x0 + s.dx * len, y1 = y0 + s.dy * len;
  const int ix0 = int(std::floor(std::min(x0, x1))) - 1, ix1 = int(std::ceil(std::max(x0, x1))) + 1;
  const int iy0 = int(std::floor(std::min(y0, y1))) - 1, iy1 = int(std::ceil(std::max(y0, y1))) + 1;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const float px = float(ix) + 0.5f - x0, py = float(iy) + 0.5f - y0;
      const float along = std::clamp(px * s.dx + py * s.dy, 0.0f, len);
      const float ex = px - along * s.dx, ey = py - along * s.dy;
      const float c = std::clamp(1.0f - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
      if (c > 0.0f) f(static_cast<std::size_t>((iy & (n - 1)) * n + (ix & (n - 1))), c);
    }
}

}  // namespace

const TonalArtMap& TonalArtMap::shared() {
  static const TonalArtMap map;
  return map;
}

TonalArtMap::TonalArtMap() {
  for (auto& tone : ink_)
    for (int l = 0; l < kLevels; ++l) tone[l].assign(static_cast<std::size_t>(size(l)) * size(l), 0.0f);
  std::array<std::array<double, kLevels>, kTones> sum{};  // running ink sums
  std::mt19937 rng(2001);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto draw = [&](const Stroke& s, int tone0, int level0) {
    for (int tone = tone0; tone < kTones; ++tone)
      for (int level = level0; level >= 0; --level)  // this level and every finer one
        for_stroke_texels(s, size(level), [&](std::size_t i, float c) {
          float& ink = ink_[tone][level][i];
          if (c > ink) sum[tone][level] += c - ink, ink = c;
        });
  };
  for (int tone = 0; tone < kTones; ++tone) {
    const bool cross = kCoverage[tone] > 0.5f;
    for (int level = kLevels - 1; level >= 0; --level) {
      const int n = size(level);
      const double target = double(kCoverage[tone]) * n * n;
      for (int guard = 0; sum[tone][level] < target && guard < 100000; ++guard) {
        Stroke best{};
        float best_gain = -1;
        for (int c = 0; c < 8; ++c) {
          const bool vertical = cross && unit(rng) < 0.5f;
          const float tilt = (unit(rng) - 0.5f) * 0.1f;  // a slightly uneven hand
          Stroke s{unit(rng), unit(rng), vertical ? tilt : 1.0f, vertical ? 1.0f : tilt, 0.25f + 0.3f * unit(rng)};
          const float norm = std::sqrt(s.dx * s.dx + s.dy * s.dy);
          s.dx /= norm, s.dy /= norm;
          float gain = 0;
          for_stroke_texels(s, n, [&](std::size_t i, float cov) { gain += std::max(cov - ink_[tone][level][i], 0.0f); });
          gain /= s.len;
          if (gain > best_gain) best_gain = gain, best = s;
        }
        draw(best, tone, level);
      }
    }
  }
}

float TonalArtMap::mean(int tone, int level) const {
  double s = 0;
  for (float v : ink_[tone][level]) s += v;
  return float(s / double(ink_[tone][level].size()));
}

float TonalArtMap::coverage(float darkness, float u, float v, int level) const {
  const int n = size(level);
  const int s = static_cast<int>(std::floor(u * float(n))), t = static_cast<int>(std::floor(v * float(n)));
  // Bracketing targets: paper (0) below the first tone, solid ink (1) above the last.
  float lo_target = 0, lo = 0;
  for (int tone = 0; tone < kTones; ++tone) {
    const float hi = texel(tone, level, s, t);
    if (darkness <= kCoverage[tone]) {
      const float w = (darkness - lo_target) / (kCoverage[tone] - lo_target);
      return std::max(w, 0.0f) * hi + (1.0f - std::max(w, 0.0f)) * lo;
    }
    lo_target = kCoverage[tone], lo = hi;
  }
  const float w = std::min((darkness - lo_target) / (1.0f - lo_target), 1.0f);
  return w + (1.0f - w) * lo;
}

}  // namespace valgus::shading
