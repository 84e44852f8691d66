#pragma once
// PNG and JPEG files written by the tests themselves (libpng, libjpeg), into
// memory, so that the decoders are checked against codes the test chose.
#include <cstdint>
#include <vector>

namespace valgus {

// color_type is libpng's (PNG_COLOR_TYPE_GRAY, _RGB, _RGBA, _GA, _PALETTE);
// `samples` holds width * height * channels values of bit_depth bits (8 or
// 16, palette indices for PALETTE). `palette`: RGB triples; `trns`: the
// palette entries' alphas.
std::vector<std::uint8_t> write_test_png(int width, int height, int color_type, int bit_depth,
                                         const std::vector<std::uint16_t>& samples,
                                         const std::vector<std::uint8_t>& palette = {},
                                         const std::vector<std::uint8_t>& trns = {});

// Quality-100 baseline JPEG, 1 (grey) or 3 (RGB) components.
std::vector<std::uint8_t> write_test_jpeg(int width, int height, int components, const std::vector<std::uint8_t>& samples);

}  // namespace valgus
