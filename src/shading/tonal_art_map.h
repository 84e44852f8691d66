#pragma once
// Tonal art maps (Praun, Hoppe, Webb and Finkelstein 2001, "Real-time
// hatching"): a few textures of hatching strokes of increasing density, one
// per tone, each with its own mip levels. Strokes are nested: every stroke
// of a lighter tone is in every darker tone, and every stroke of a coarser
// level is in every finer level, drawn at the same width in texels (one), so
// a stroke stays about a pixel wide at any distance and the images blend
// without strokes popping. Generated here, deterministically: strokes are
// added to the lightest tone's coarsest level first, each the best of a few
// random candidates (the one that covers the most new ink, Praun's
// "progressive" choice simplified), until the level's mean coverage reaches
// the tone's target; darker tones add cross-hatching (vertical strokes)
// above half coverage.
#include <array>
#include <vector>

namespace valgus::shading {

class TonalArtMap {
 public:
  static constexpr int kTones = 6;
  static constexpr int kLevels = 4;        // 256, 128, 64, 32 texels
  static constexpr int kFinestSize = 256;
  // Target ink coverage of each tone image.
  static constexpr std::array<float, kTones> kCoverage{0.12f, 0.26f, 0.40f, 0.54f, 0.68f, 0.82f};

  // The map every hatched material uses (built once, on first use).
  static const TonalArtMap& shared();

  static int size(int level) { return kFinestSize >> level; }
  // Ink coverage in [0, 1] of tone image `tone` at texel (s, t) of `level`
  // (wrapping).
  float texel(int tone, int level, int s, int t) const {
    const int n = size(level);
    return ink_[tone][level][static_cast<std::size_t>((t & (n - 1)) * n + (s & (n - 1)))];
  }
  // Mean coverage of one image (for tests and docs).
  float mean(int tone, int level) const;

  // Ink coverage for darkness d = 1 - tone in [0, 1] at texture point
  // (u, v) (in repeats of the texture) on mip `level`: the two tone images
  // whose targets bracket d blended linearly (0 below the first: paper; 1
  // above the last target: solid ink blended in).
  float coverage(float darkness, float u, float v, int level) const;

 private:
  TonalArtMap();
  std::array<std::array<std::vector<float>, kLevels>, kTones> ink_;
};

}  // namespace valgus::shading
