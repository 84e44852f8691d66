#pragma once
// A linear-light RGB float image and its writers. Row 0 is the top.
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace valgus {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;  // row-major, row 0 at the top, linear RGB

  Image() = default;
  Image(int w, int h, glm::vec3 fill = glm::vec3(0))
      : width(w), height(h), pixels(static_cast<size_t>(w) * h, fill) {}
  glm::vec3& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const glm::vec3& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// 8-bit sRGB-encoded RGB: what PNG and PPM files hold. The renderer writes
// it directly (3 bytes per pixel instead of the float image's 12) when the
// output needs no more.
struct SrgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, row 0 at the top, R G B per pixel

  SrgbImage() = default;
  SrgbImage(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
};

// IEC 61966-2-1 sRGB transfer function on [0, 1] (input clamped).
float srgb_encode(float linear);
float srgb_decode(float encoded);
// The same decoding in double, unclamped: for tables computed once.
double srgb_decode_exact(double encoded);
// The 8-bit code nearest to 255 * srgb_encode(linear), halves rounded up,
// exact for every float (not merely to float precision): clamped to [0, 1],
// NaN taken as 0.
std::uint8_t srgb_encode_8bit(float linear);
SrgbImage to_srgb(const Image& image);

enum class ImageFormat { png, ppm, exr };
// The format named by the file's extension (any case); throws valgus::Error
// for any other.
ImageFormat image_format(const std::string& path);

enum class ExrPrecision { full_float, half_float };

struct WriteOptions {
  ExrPrecision exr = ExrPrecision::full_float;
};

// Chooses the format by extension: .png (8-bit sRGB), .ppm (P6, 8-bit sRGB),
// .exr (linear float). Writes to a temporary file beside `path`, then renames,
// so an existing file is never left half-written. Throws valgus::Error.
void write_image(const std::string& path, const Image& image, const WriteOptions& options = {});
// .png or .ppm only: an 8-bit image cannot become a linear float EXR.
void write_image(const std::string& path, const SrgbImage& image);

// Reads an 8-bit PNG back (decoded to linear); used by tests and tools.
Image read_png(const std::string& path);

}  // namespace valgus
