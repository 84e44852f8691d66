#include "geometry/height_field.h"

#include <algorithm>

namespace valgus {

Mesh height_field_mesh(int width, int height, const std::vector<float>& samples) {
  Mesh mesh;
  const float span = float(std::max(width, height) - 1);
  mesh.positions.reserve(samples.size());
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      mesh.positions.push_back({(float(i) - 0.5f * float(width - 1)) / span, samples[std::size_t(j) * width + i],
                                (float(j) - 0.5f * float(height - 1)) / span});
  mesh.triangles.reserve(std::size_t(width - 1) * (height - 1) * 2);
  for (int j = 0; j + 1 < height; ++j)
    for (int i = 0; i + 1 < width; ++i) {
      const auto v = static_cast<std::uint32_t>(j * width + i), w = static_cast<std::uint32_t>(width);
      // Seen from +y with -z (row 0) away: v, v+w (south), v+1 (east) turn counter-clockwise.
      mesh.triangles.push_back({v, v + w, v + 1});
      mesh.triangles.push_back({v + 1, v + w, v + w + 1});
    }
  return mesh;
}

}  // namespace valgus
