#include "raster/screen_edges.h"

#include <tbb/parallel_for.h>

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::raster {
namespace {

bool screen_outlined(const Object& o) { return o.outline.enabled && o.outline.method == OutlineMethod::screen; }

}  // namespace

bool ScreenEdges::begin(const Scene& scene, int width, int height) {
  if (std::none_of(scene.objects.begin(), scene.objects.end(), screen_outlined)) return false;
  width_ = width, height_ = height;
  const std::size_t n = std::size_t(width_) * height_;
  normal_matrix_.clear();
  for (const Object& o : scene.objects) normal_matrix_.push_back(glm::inverseTranspose(glm::mat3(o.model)));
  object_.resize(n), normal_.resize(n), point_.resize(n), edge_.resize(n), owner_right_.resize(n), owner_down_.resize(n);
  return true;
}

void ScreenEdges::store(const Frame& frame, const TileBuffers& buffers, const TileRect& rect) {
  // Neighbouring pixels mostly show the same triangle: its object and
  // normal are worked out once per run of equal ids.
  std::uint32_t last = TileBuffers::kEmpty, last_object = kBackground;
  glm::vec3 last_normal(0);
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      const std::uint32_t id = buffers.id[(y - rect.y0) * kTileSize + (x - rect.x0)];
      if (id == TileBuffers::kEmpty) {
        object_[i] = kBackground;
        continue;
      }
      if (id == last) {
        object_[i] = last_object, normal_[i] = last_normal;
        continue;
      }
      const TileEntry& e = buffers.entries[id];
      // The object whose vertices hold the triangle's (vertex bases increase).
      const auto next = std::upper_bound(frame.objects.begin(), frame.objects.end(), e.vertex[0],
                                         [](std::uint32_t v, const ObjectFrame& o) { return v < o.vertex_base; });
      const ObjectFrame& object = *(next - 1);
      const std::vector<glm::vec3>& p = object.mesh->positions;
      const std::uint32_t base = object.vertex_base;
      const glm::vec3 n = glm::cross(p[e.vertex[1] - base] - p[e.vertex[0] - base], p[e.vertex[2] - base] - p[e.vertex[0] - base]);
      const auto o = static_cast<std::uint32_t>(next - 1 - frame.objects.begin());
      const glm::vec3 world = normal_matrix_[o] * n;
      last = id, last_object = o, last_normal = glm::normalize(e.back_face ? -world : world);
      object_[i] = o, normal_[i] = last_normal;
    }
}

void ScreenEdges::find(const Scene& scene, const Frame& frame, const std::vector<float>& depth) {
  const glm::mat4 inverse_vp = glm::inverse(frame.view_projection);
  // Every pixel centre's world point, from its window depth.
  tbb::parallel_for(0, height_, [&](int y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      if (object_[i] == kBackground) continue;
      const glm::vec4 h = inverse_vp * glm::vec4(2 * (float(x) + 0.5f) / float(width_) - 1,
                                                 1 - 2 * (float(y) + 0.5f) / float(height_), 2 * depth[i] - 1, 1);
      point_[i] = glm::vec3(h) / h.w;
    }
  });
  const glm::vec3 view_dir = glm::normalize(scene.camera.target - scene.camera.eye);
  // Whether pixel b's point lies off pixel a's tangent plane: the ray
  // through b (unit direction u) meets a's plane |n.(p_a - p_b)| / |n.u|
  // from p_b, compared with p_b's distance from the eye.
  auto off_plane = [&](std::size_t a, std::size_t b, float tolerance) {
    const glm::vec3& pb = point_[b];
    const glm::vec3 to_b = pb - frame.eye;
    const glm::vec3& n = normal_[a];
    // |n.u| times the distance: |n.to_b| for a perspective ray (u = to_b / |to_b|).
    const float along = scene.camera.orthographic ? glm::length(to_b) * std::abs(glm::dot(n, view_dir))
                                                  : std::abs(glm::dot(n, to_b));
    return std::abs(glm::dot(n, point_[a] - pb)) > tolerance * along;
  };
  cos_crease_.clear();
  for (const Object& o : scene.objects) cos_crease_.push_back(std::cos(glm::radians(o.outline.crease_angle_deg)));
  auto classify = [&](std::size_t a, std::size_t b, std::uint32_t& owner) {
    const std::uint32_t oa = object_[a], ob = object_[b];
    if (oa == ob) {
      if (oa == kBackground) return false;
      const OutlineStyle& s = scene.objects[oa].outline;
      if (!screen_outlined(scene.objects[oa])) return false;
      owner = oa;
      if (s.crease && glm::dot(normal_[a], normal_[b]) < cos_crease_[oa]) return true;
      return s.silhouette && off_plane(a, b, s.depth_jump) && off_plane(b, a, s.depth_jump);
    }
    owner = ob == kBackground || (oa != kBackground && depth[a] <= depth[b]) ? oa : ob;
    return screen_outlined(scene.objects[owner]) && scene.objects[owner].outline.silhouette;
  };
  tbb::parallel_for(0, height_, [&](int y) {
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = std::size_t(y) * width_ + x;
      std::uint8_t bits = 0;
      if (x + 1 < width_ && classify(i, i + 1, owner_right_[i])) bits |= 1;
      if (y + 1 < height_ && classify(i, i + width_, owner_down_[i])) bits |= 2;
      edge_[i] = bits;
    }
  });
}

}  // namespace valgus::raster
