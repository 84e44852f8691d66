#pragma once
// One writer per file format; write_image() picks one by extension.
#include <valgus/image.h>

#include <string>

namespace valgus {

void write_png(const std::string& path, const SrgbImage& image);
void write_ppm(const std::string& path, const SrgbImage& image);
void write_exr(const std::string& path, const Image& image, ExrPrecision precision);

}  // namespace valgus
