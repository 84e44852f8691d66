// Every image file goes through a temporary file beside its path and a
// rename (image/atomic_file.h), whatever the format.
#include "image/atomic_file.h"
#include "image/formats.h"

#include <valgus/error.h>

#include <algorithm>
#include <filesystem>

namespace valgus {

ImageFormat image_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".ppm") return ImageFormat::ppm;
  if (ext == ".exr") return ImageFormat::exr;
  throw Error(path + ": unknown image format '" + ext + "' (use .png, .ppm or .exr)");
}

void write_image(const std::string& path, const Image& image, const WriteOptions& options) {
  const ImageFormat format = image_format(path);
  if (format != ImageFormat::exr) return write_image(path, to_srgb(image));
  write_atomically(path, [&](const std::string& temp) { write_exr(temp, image, options.exr); });
}

void write_image(const std::string& path, const SrgbImage& image) {
  const ImageFormat format = image_format(path);
  if (format == ImageFormat::exr) throw Error(path + ": EXR holds linear light; render into a float image for it");
  write_atomically(path, [&](const std::string& temp) {
    if (format == ImageFormat::png)
      write_png(temp, image);
    else
      write_ppm(temp, image);
  });
}

}  // namespace valgus
