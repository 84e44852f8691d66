#pragma once
// Labels of index contours on maps (docs/npr.md, "Maps"). While tiles are
// stylised, every pixel of a labelled map keeps its height, the height's
// screen gradient and its colour before contour lines. After the frame, labels
// are placed where an index contour runs nearly straight through a box the
// size of its text that no other contour crosses, at least `label_spacing`
// apart along one contour, and drawn upright (never upside down) along the
// line, whose ink is taken away under the box (the gap in the line).
#include <valgus/image.h>
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace valgus::raster {

class ContourLabels {
 public:
  // Whether some map material labels its index contours; if so, sizes and
  // clears the per-pixel store for a frame of width x height pixels (more
  // than the image's with supersampling: label sizes and spacing scale along).
  bool begin(const Scene& scene, int width, int height);
  // One pixel of a labelled map (from stylise_tile; tiles in parallel, each
  // pixel written once).
  void store(int x, int y, std::uint32_t material, float height, glm::vec2 height_per_px, const glm::vec3& base) {
    const std::size_t i = std::size_t(y) * width_ + x;
    samples_[i] = {height, height_per_px, base, material};
  }
  // Places the labels and draws them with their gaps into the image.
  void draw(const Scene& scene, Image& image);
  void draw(const Scene& scene, SrgbImage& image);

 private:
  struct Label {
    glm::vec2 centre;           // on the contour line, in window pixels
    glm::vec2 along;            // unit direction of reading, x >= 0 (upright)
    float half_length, half_height;  // the gap: text plus a margin
    std::uint32_t material;
    std::int64_t level;         // contour index k (height k * interval)
    std::string text;
  };
  static constexpr std::uint32_t kNone = ~0u;
  struct Sample {
    float height = 0;
    glm::vec2 gradient{0};
    glm::vec3 base{0};
    std::uint32_t material = kNone;
  };
  void place(const Scene& scene);
  bool fits(const Label& label, float interval) const;
  template <typename Pixels>
  void paint(const Scene& scene, Pixels& pixels);

  int width_ = 0, height_ = 0;
  float pixel_scale_ = 1;  // frame pixels per image pixel
  std::vector<Sample> samples_;
  std::vector<std::uint8_t> taken_;  // pixels under a placed label's box
  std::vector<Label> labels_;
};

}  // namespace valgus::raster
