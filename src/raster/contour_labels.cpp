#include "raster/contour_labels.h"

#include "image/font.h"
#include "raster/srgb_decode_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

namespace valgus::raster {
namespace {

const MapStyle* labelled_map(const Material& m) {
  const NprStyle& s = m.npr;
  const bool on = s.model == NprModel::map && s.map.contour_interval > 0 && s.map.index_every > 0 && s.map.labels;
  return on ? &s.map : nullptr;
}

// The height k * interval in map units, with as many decimals as the
// interval in those units needs (up to 4): 0.02 * 5000 -> "100", 0.1 -> "0.3".
std::string label_text(const MapStyle& style, std::int64_t k) {
  const double step = double(style.contour_interval) * style.label_scale;
  int decimals = 0;
  while (decimals < 4 && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
                             1e-3 * std::pow(10.0, decimals) * step)
    ++decimals;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, double(k) * step);
  return text;
}

// Margins of the gap about the text, in ems: along the line, so that the
// line visibly stops before the first and after the last glyph; across it,
// so that the box also clears a line wider than the text is tall.
constexpr float kMarginAlong = 0.35f, kMarginAcross = 0.15f;

}  // namespace

bool ContourLabels::begin(const Scene& scene, int width, int height) {
  if (std::none_of(scene.materials.begin(), scene.materials.end(),
                   [](const Material& m) { return labelled_map(m) != nullptr; }))
    return false;
  width_ = width, height_ = height;
  pixel_scale_ = float(width) / float(scene.width);
  samples_.assign(std::size_t(width_) * height_, Sample{});
  return true;
}

// The box fits where every sample point inside it is a pixel of the same
// material whose height is less than one interval from the label's contour
// (so no other contour crosses the box), the line stays near the box's
// centre line (it runs nearly straight), and no earlier label's box is there.
bool ContourLabels::fits(const Label& label, float interval) const {
  const glm::vec2 up(label.along.y, -label.along.x);
  const float level_height = float(label.level) * interval;
  const int steps_s = int(std::ceil(label.half_length)), steps_v = int(std::ceil(label.half_height));
  for (int i = -steps_s; i <= steps_s; ++i)
    for (int j = -steps_v; j <= steps_v; ++j) {
      const float s = label.half_length * float(i) / float(steps_s), v = label.half_height * float(j) / float(steps_v);
      const glm::vec2 q = label.centre + s * label.along + v * up;
      const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
      if (x < 0 || y < 0 || x >= width_ || y >= height_) return false;
      const std::size_t at = std::size_t(y) * width_ + x;
      const Sample& p = samples_[at];
      if (p.material != label.material || taken_[at]) return false;
      const float off = std::abs(p.height - level_height);
      if (!(off < interval)) return false;
      const float slope = glm::length(p.gradient);
      if (j == 0 && !(off <= 0.5f * label.half_height * slope)) return false;
    }
  return true;
}

// Candidates in scan order: the pixels an index contour passes through
// (within half a pixel of its first-order distance), moved onto the line by
// one Newton step; the first that fits is taken, then no other on the same
// contour closer than the spacing.
void ContourLabels::place(const Scene& scene) {
  labels_.clear();
  taken_.assign(samples_.size(), 0);
  Font& font = default_font();
  std::map<std::pair<std::uint32_t, std::int64_t>, std::string> texts;
  std::map<std::string, float> widths;
  std::map<float, float> caps;  // capital height by text size
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Sample& p = samples_[std::size_t(y) * width_ + x];
      if (p.material == kNone) continue;
      const MapStyle& style = scene.materials[p.material].npr.map;
      const float slope = glm::length(p.gradient);
      if (!(slope > 0)) continue;
      const auto k = static_cast<std::int64_t>(std::llround(p.height / style.contour_interval));
      if (k % style.index_every != 0) continue;
      const float distance = (p.height - float(k) * style.contour_interval) / slope;
      if (std::abs(distance) > 0.5f) continue;
      Label label;
      label.centre = glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - distance * p.gradient / slope;
      if (std::any_of(labels_.begin(), labels_.end(), [&](const Label& o) {
            return o.material == p.material && o.level == k &&
                   glm::distance(o.centre, label.centre) < style.label_spacing_px * pixel_scale_;
          }))
        continue;
      // Along the line: the gradient turned a quarter; upright means read
      // left to right (x > 0), or bottom to top on a vertical line.
      label.along = glm::vec2(-p.gradient.y, p.gradient.x) / slope;
      if (label.along.x < 0 || (label.along.x == 0 && label.along.y > 0)) label.along = -label.along;
      label.material = p.material, label.level = k;
      auto text = texts.find({p.material, k});
      if (text == texts.end()) text = texts.emplace(std::pair{p.material, k}, label_text(style, k)).first;
      label.text = text->second;
      auto width = widths.find(label.text);
      if (width == widths.end())
        width = widths.emplace(label.text, float(font.width(label.text, style.label_size_px * pixel_scale_))).first;
      const float size = style.label_size_px * pixel_scale_;
      label.half_length = 0.5f * width->second + kMarginAlong * size;
      auto cap = caps.find(size);
      if (cap == caps.end()) cap = caps.emplace(size, float(font.cap_height(size))).first;
      label.half_height = std::max(0.5f * cap->second, 0.5f * style.index_width_px * pixel_scale_ + 0.5f) +
                          kMarginAcross * size;
      if (!fits(label, style.contour_interval)) continue;
      // Mark the box, grown by the along-margin, as taken.
      const float reach = label.half_length + label.half_height + kMarginAlong * size;
      const glm::vec2 up(label.along.y, -label.along.x);
      for (int j = std::max(0, int(label.centre.y - reach)); j < std::min(height_, int(label.centre.y + reach) + 1); ++j)
        for (int i = std::max(0, int(label.centre.x - reach)); i < std::min(width_, int(label.centre.x + reach) + 1); ++i) {
          const glm::vec2 d = glm::vec2(float(i) + 0.5f, float(j) + 0.5f) - label.centre;
          if (std::abs(glm::dot(d, label.along)) <= label.half_length + kMarginAlong * size &&
              std::abs(glm::dot(d, up)) <= label.half_height + kMarginAlong * size)
            taken_[std::size_t(j) * width_ + i] = 1;
        }
      labels_.push_back(std::move(label));
    }
}

// Each label: the contour ink taken away under its box (the pixel's colour
// before contours, with an anti-aliased edge), then its text, rendered
// horizontally by the font and sampled bilinearly in the label's frame.
template <typename Pixels>
void ContourLabels::paint(const Scene& scene, Pixels& pixels) {
  Font& font = default_font();
  std::map<std::string, Coverage> glyphs;
  for (const Label& label : labels_) {
    const MapStyle& style = scene.materials[label.material].npr.map;
    auto mask = glyphs.find(label.text);
    if (mask == glyphs.end())
      mask = glyphs.emplace(label.text, font.render(label.text, {0, 0}, style.label_size_px * pixel_scale_,
                                                    HAlign::centre, VAlign::middle)).first;
    const Coverage& text = mask->second;
    auto sample_text = [&](float X, float Y) {
      const float u = X - 0.5f, v = Y - 0.5f;
      const int i = int(std::floor(u)), j = int(std::floor(v));
      const float fu = u - float(i), fv = v - float(j);
      return (1 - fv) * ((1 - fu) * text.at(i, j) + fu * text.at(i + 1, j)) +
             fv * ((1 - fu) * text.at(i, j + 1) + fu * text.at(i + 1, j + 1));
    };
    const glm::vec2 up(label.along.y, -label.along.x);
    const float reach = label.half_length + label.half_height + 1;
    for (int y = std::max(0, int(label.centre.y - reach)); y < std::min(height_, int(label.centre.y + reach) + 1); ++y)
      for (int x = std::max(0, int(label.centre.x - reach)); x < std::min(width_, int(label.centre.x + reach) + 1); ++x) {
        const glm::vec2 d = glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - label.centre;
        const float s = glm::dot(d, label.along), v = glm::dot(d, up);
        const float gap = std::clamp(std::min(label.half_length - std::abs(s), label.half_height - std::abs(v)) + 0.5f,
                                     0.0f, 1.0f);
        const float ink = sample_text(s, -v);
        if (gap <= 0 && ink <= 0) continue;
        glm::vec3 c = pixels.get(x, y);
        const Sample& p = samples_[std::size_t(y) * width_ + x];
        if (p.material == label.material) c = glm::mix(c, p.base, gap);
        pixels.put(x, y, glm::mix(c, style.contour_color, ink));
      }
  }
}

namespace {

struct FloatTarget {
  Image& image;
  glm::vec3 get(int x, int y) const { return image.at(x, y); }
  void put(int x, int y, const glm::vec3& c) { image.at(x, y) = c; }
};

// Blends in linear light, as the float image does.
struct SrgbTarget {
  SrgbImage& image;
  const std::array<float, 256>& linear = srgb_decode_table();
  glm::vec3 get(int x, int y) const {
    const std::uint8_t* code = image.rgb.data() + 3 * (std::size_t(y) * image.width + x);
    return {linear[code[0]], linear[code[1]], linear[code[2]]};
  }
  void put(int x, int y, const glm::vec3& c) {
    std::uint8_t* code = image.rgb.data() + 3 * (std::size_t(y) * image.width + x);
    for (int k = 0; k < 3; ++k) code[k] = srgb_encode_8bit(c[k]);
  }
};

}  // namespace

void ContourLabels::draw(const Scene& scene, Image& image) {
  place(scene);
  FloatTarget target{image};
  paint(scene, target);
}

void ContourLabels::draw(const Scene& scene, SrgbImage& image) {
  place(scene);
  SrgbTarget target{image};
  paint(scene, target);
}

}  // namespace valgus::raster
