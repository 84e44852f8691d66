// next_mip_level: a box filter over each new texel's exact footprint in the
// level above. Separable: one axis, then the other, with weights that are the
// overlap of [i r, (i + 1) r) (r = parent size / new size) with each parent
// texel, divided by r. For even sizes that is the 2 x 2 box (weights 1/2,
// 1/2); for odd sizes nothing is dropped (a 5-texel row becomes 2 texels
// with weights 0.4 0.4 0.2 | 0.2 0.4 0.4).
#include <valgus/texture.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace valgus {
namespace {

struct Tap {
  int first = 0;        // first parent texel under the footprint
  double weight[3] = {};  // at most 3 parent texels: r = n / floor(n / 2) <= 3
  int count = 0;
};

std::vector<Tap> box_taps(int parent, int size) {
  std::vector<Tap> taps(size);
  const double r = static_cast<double>(parent) / size;
  for (int i = 0; i < size; ++i) {
    const double lo = i * r, hi = (i + 1) * r;
    Tap& tap = taps[i];
    tap.first = static_cast<int>(std::floor(lo));
    for (int k = tap.first; k < parent && k < hi && tap.count < 3; ++k) {
      const double overlap = std::min<double>(hi, k + 1) - std::max<double>(lo, k);
      tap.weight[tap.count++] = overlap / r;
    }
  }
  return taps;
}

}  // namespace

TextureLevel next_mip_level(const TextureLevel& level, int channels) {
  TextureLevel next;
  next.width = std::max(1, level.width / 2);
  next.height = std::max(1, level.height / 2);
  const std::vector<Tap> tx = box_taps(level.width, next.width);
  const std::vector<Tap> ty = box_taps(level.height, next.height);
  // Each new row j: the parent rows under its footprint filtered along x
  // (in double, so that the two passes round once), then those rows summed
  // along y. A parent row is filtered once per new row that reads it (once
  // for even heights), so nothing of the size of a level is held besides the
  // result. Rows are independent: a 2048 x 2048 level is built on all threads
  // (loading DamagedHelmet builds five chains).
  next.texels.resize(std::size_t(next.width) * next.height * channels);
  tbb::parallel_for(0, next.height, [&](int j) {
    const Tap& tap = ty[j];
    std::vector<double> rows(std::size_t(tap.count) * next.width * channels);
    for (int k = 0; k < tap.count; ++k) {
      const float* src = level.texels.data() + std::size_t(tap.first + k) * level.width * channels;
      double* row = rows.data() + std::size_t(k) * next.width * channels;
      for (int i = 0; i < next.width; ++i)
        for (int c = 0; c < channels; ++c) {
          double sum = 0;
          for (int m = 0; m < tx[i].count; ++m) sum += tx[i].weight[m] * src[(tx[i].first + m) * channels + c];
          row[i * channels + c] = sum;
        }
    }
    for (int i = 0; i < next.width; ++i) {
      for (int c = 0; c < channels; ++c) {
        double sum = 0;
        for (int k = 0; k < tap.count; ++k) sum += tap.weight[k] * rows[(std::size_t(k) * next.width + i) * channels + c];
        next.texels[(std::size_t(j) * next.width + i) * channels + c] = static_cast<float>(sum);
      }
    }
  });
  return next;
}

}  // namespace valgus
