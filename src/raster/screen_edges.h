#pragma once
// Screen-space outlines (docs/npr.md, "Outlines", method "screen"): edges
// found between neighbouring pixels from the frame's depth, face-normal and
// object-id buffers, as a fast alternative to the mesh's edge list (one pass
// over the pixels, independent of the triangle count, no depth test needed:
// only visible edges are found).
//  * object id changes (or surface against background): silhouette, owned by
//    the nearer side;
//  * the same object, but each pixel's tangent plane predicts the other's
//    point off by more than `depth_jump` of its distance from the eye: a
//    depth discontinuity, silhouette;
//  * normals differ by more than the crease angle: crease.
#include "raster/frame.h"
#include "raster/tile.h"

#include <valgus/scene.h>

#include <cstdint>
#include <vector>

namespace valgus::raster {

class ScreenEdges {
 public:
  static constexpr std::uint32_t kBackground = ~0u;
  // Whether some outlined object uses the screen method; sizes the buffers.
  bool begin(const Scene& scene, int width, int height);  // the frame's pixels
  // Keeps a tile's object ids and face normals (tiles in parallel).
  void store(const Frame& frame, const TileBuffers& buffers, const TileRect& rect);
  // Finds the edges, then calls line(cx, cy, object) for each crossing
  // between a pixel and its right or lower neighbour: (cx, cy) is the
  // midpoint of the two pixel centres, `object` the outlined object it
  // belongs to. `depth` is the frame's window depth.
  template <typename Line>
  void for_each_crossing(const Scene& scene, const Frame& frame, const std::vector<float>& depth, Line&& line);

 private:
  void find(const Scene& scene, const Frame& frame, const std::vector<float>& depth);
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> object_;
  std::vector<glm::vec3> normal_;  // world face normal, towards the viewer
  std::vector<glm::vec3> point_;   // world point of the pixel centre
  std::vector<std::uint8_t> edge_; // bit 0: edge to the right neighbour, bit 1: below
  std::vector<std::uint32_t> owner_right_, owner_down_;
  std::vector<float> cos_crease_;  // per object
  std::vector<glm::mat3> normal_matrix_;  // per object: the inverse transpose of its model matrix
};

template <typename Line>
void ScreenEdges::for_each_crossing(const Scene& scene, const Frame& frame, const std::vector<float>& depth,
                                    Line&& line) {
  find(scene, frame, depth);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      if (edge_[i] & 1) line(float(x) + 1.0f, float(y) + 0.5f, owner_right_[i]);
      if (edge_[i] & 2) line(float(x) + 0.5f, float(y) + 1.0f, owner_down_[i]);
    }
}

}  // namespace valgus::raster
