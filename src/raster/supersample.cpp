#include "raster/supersample.h"

#include "raster/srgb_rows.h"

#include <tbb/parallel_for.h>

#include <vector>

namespace valgus::raster {
namespace {

// Output row y as linear RGB: each pixel the mean of its N x N fine pixels,
// summed in a fixed order (row by row) so every run gives the same floats.
void mean_row(const Image& fine, int n, int y, int width, float* rgb) {
  const float inv = 1.0f / float(n * n);
  for (int x = 0; x < width; ++x) {
    glm::vec3 sum(0);
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) sum += fine.at(n * x + a, n * y + b);
    sum *= inv;
    rgb[3 * x] = sum.x, rgb[3 * x + 1] = sum.y, rgb[3 * x + 2] = sum.z;
  }
}

}  // namespace

void downsample(const Image& fine, int n, Image& out) {
  tbb::parallel_for(0, out.height, [&](int y) { mean_row(fine, n, y, out.width, &out.at(0, y).x); });
}

void downsample(const Image& fine, int n, SrgbImage& out) {
  tbb::parallel_for(0, out.height, [&](int y) {
    thread_local std::vector<float> row;
    row.resize(3 * std::size_t(out.width));
    mean_row(fine, n, y, out.width, row.data());
    encode_srgb(row.data(), row.size(), out.rgb.data() + 3 * std::size_t(y) * out.width);
  });
}

}  // namespace valgus::raster
