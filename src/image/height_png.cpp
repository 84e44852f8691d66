#include "image/height_png.h"
#include "image/libpng_support.h"

#include <valgus/error.h>

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace valgus {
using png_support::File;
using png_support::on_error;
using png_support::on_warning;

HeightMap read_height_png(const std::string& path) {
  File file{std::fopen(path.c_str(), "rb")};
  if (!file.f) throw Error(path + ": cannot open");
  std::string message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw Error(path + ": out of memory");
  }
  HeightMap map;
  std::vector<png_byte> data;
  std::vector<png_bytep> rows;
  std::string problem;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(path + ": not a readable PNG: " + message);
  }
  png_init_io(png, file.f);
  png_read_info(png, info);
  const int type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  if (type != PNG_COLOR_TYPE_GRAY && type != PNG_COLOR_TYPE_GRAY_ALPHA)
    problem = "a height map must be a grayscale PNG";
  else if (w < 2 || h < 2 || w > kMaxHeightMapSide || h > kMaxHeightMapSide)
    problem = "a height map must be 2 to " + std::to_string(kMaxHeightMapSide) + " pixels on each side, got " +
              std::to_string(w) + " x " + std::to_string(h);
  if (!problem.empty()) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(path + ": " + problem);
  }
  png_set_strip_alpha(png);
  png_set_expand_gray_1_2_4_to_8(png);
  if (depth == 16) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_read_update_info(png, info);
  const int bytes = depth == 16 ? 2 : 1;
  data.resize(std::size_t(w) * h * bytes);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = data.data() + std::size_t(y) * w * bytes;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  map.width = int(w), map.height = int(h);
  map.samples.resize(std::size_t(w) * h);
  for (std::size_t i = 0; i < map.samples.size(); ++i) {
    if (bytes == 2) {
      std::uint16_t code;
      std::memcpy(&code, data.data() + 2 * i, 2);
      map.samples[i] = float(code) / 65535.0f;
    } else {
      map.samples[i] = float(data[i]) / 255.0f;
    }
  }
  return map;
}

}  // namespace valgus
