#pragma once
// Supersampling (docs/design.md, "Multisampling"): the frame rendered at
// N x N times the pixels, each fine pixel a sample shaded at its own centre,
// then box-filtered in linear light: output pixel (i, j) is the mean of
// fine pixels (N i + a, N j + b), 0 <= a, b < N, encoded to sRGB only after.
#include <valgus/image.h>

namespace valgus::raster {

// Rows in parallel, in the caller's oneTBB arena.
void downsample(const Image& fine, int n, Image& out);
void downsample(const Image& fine, int n, SrgbImage& out);

}  // namespace valgus::raster
