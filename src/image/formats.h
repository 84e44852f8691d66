#pragma once
// One writer per file format; write_image() picks one by extension.
#include "texture/image_header.h"

#include <valgus/image.h>

#include <string>

namespace valgus {

void write_png(const std::string& path, const SrgbImage& image);
void write_ppm(const std::string& path, const SrgbImage& image);
void write_exr(const std::string& path, const Image& image, ExrPrecision precision);

// read_png (valgus/image.h: any PNG decode_image reads, to linear RGB; grey
// spreads over RGB, alpha is dropped), refused by `check` from the header
// before the rows are decoded (an NPR ramp's width), and files over
// kMaxReadPngBytes before they are read.
inline constexpr std::uint64_t kMaxReadPngBytes = std::uint64_t{1} << 30;
Image read_png(const std::string& path, const ImageHeaderCheck& check);

}  // namespace valgus
