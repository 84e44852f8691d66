// 8-bit sRGB PNG through libpng, with its setjmp error path turned into
// valgus::Error; reading goes through the texture decoder.
#include "image/formats.h"
#include "image/libpng_support.h"
#include "io/input_file.h"
#include "texture/image_header.h"

#include <valgus/error.h>

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace valgus {
using png_support::File;
constexpr auto on_png_error = png_support::on_error;
constexpr auto on_png_warning = png_support::on_warning;

void write_png(const std::string& path, const SrgbImage& image) {
  // libpng takes row pointers to non-const bytes but only reads them.
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.rgb.data()) + static_cast<size_t>(y) * image.width * 3;

  File file{std::fopen(path.c_str(), "wb")};
  if (!file.f) throw Error(path + ": cannot open for writing");
  std::string message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Error(path + ": out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error(path + ": PNG write failed: " + message);
  }
  png_init_io(png, file.f);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_compression_level(png, 3);  // speed over the last few percent of size
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.f) != 0) throw Error(path + ": write failed");
}

Image read_png(const std::string& path) { return read_png(path, {}); }

Image read_png(const std::string& path, const ImageHeaderCheck& check) {
  const std::string bytes = read_regular_file(path, kMaxReadPngBytes);
  if (bytes.rfind("\x89PNG\r\n\x1a\n", 0) != 0) throw Error(path + ": not a PNG image");
  // The texture decoder reads every PNG flavour (one libpng reader for the
  // whole program); grey spreads over RGB, alpha is dropped.
  const DecodedImage png = decode_image(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), path, check);
  const bool grey = png.channels <= 2;
  const float max_code = png.bit_depth == 16 ? 65535.0f : 255.0f;
  Image image(png.width, png.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const size_t sample = i * png.channels + (grey ? 0 : c);
      unsigned code = png.samples[sample];
      if (png.bit_depth == 16) {
        std::uint16_t c16;
        std::memcpy(&c16, png.samples.data() + 2 * sample, 2);
        code = c16;
      }
      image.pixels[i][c] = srgb_decode(static_cast<float>(code) / max_code);
    }
  }
  return image;
}

}  // namespace valgus
