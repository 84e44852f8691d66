#include "raster/outline_pass.h"

#include "geometry/feature_edges.h"
#include "raster/srgb_decode_table.h"
#include "raster/transform.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/parallel_for.h>

namespace valgus::raster {
namespace {

// Rows per band of the parallel line drawing.
constexpr int kBandRows = 32;

}  // namespace

bool OutlinePass::begin(const Scene& scene, int width, int height) {
  const bool any = std::any_of(scene.objects.begin(), scene.objects.end(),
                               [](const Object& o) { return o.outline.enabled; });
  if (!any) return false;
  width_ = width, height_ = height;
  pixel_scale_ = float(width) / float(scene.width);
  const std::size_t n = std::size_t(width_) * height_;
  depth_.resize(n);
  if (ink_.size() != n) ink_.assign(n, Ink{});
  screen_on_ = screen_.begin(scene, width, height);
  return true;
}

void OutlinePass::store_depth(const TileBuffers& buffers, const TileRect& rect) {
  for (int y = rect.y0; y < rect.y1; ++y)
    std::copy_n(buffers.depth + (y - rect.y0) * kTileSize, rect.width(),
                depth_.data() + std::size_t(y) * width_ + rect.x0);
}

// The surface depth a line is tested against: pushed back by the surface's
// largest depth step to a neighbour (background excluded) times the line's
// reach, glPolygonOffset's slope-scaled offset, so that a line drawn on its
// own surface is not hidden by that surface however steeply it turns away
// from the eye. Computed only for the pixels lines touch.
float OutlinePass::offset_depth(int x, int y, float reach) const {
  const std::size_t i = std::size_t(y) * width_ + x;
  const float z = depth_[i];
  if (z >= 1.0f) return z;
  float slope = 0;
  auto neighbour = [&](bool inside, std::ptrdiff_t offset) {
    if (inside && depth_[i + offset] < 1.0f) slope = std::max(slope, std::abs(depth_[i + offset] - z));
  };
  neighbour(x > 0, -1), neighbour(x + 1 < width_, 1), neighbour(y > 0, -width_), neighbour(y + 1 < height_, width_);
  return std::min(z + slope * reach, 1.0f);
}

// Window depth z_w = z_ndc/2 + 1/2 back to the distance along the view
// axis: perspective d = 2 n f / ((f + n) - z_ndc (f - n)); orthographic
// d = n + z_w (f - n).
float OutlinePass::eye_depth(float window_z, const Camera& c) const {
  if (c.orthographic) return c.near + window_z * (c.far - c.near);
  const float z_ndc = 2.0f * window_z - 1.0f;
  return 2.0f * c.near * c.far / ((c.far + c.near) - z_ndc * (c.far - c.near));
}

void OutlinePass::draw_segment(glm::vec4 a, glm::vec4 b, const OutlineStyle& style, std::uint32_t object,
                               const Camera& camera, int row0, int row1, std::vector<std::uint32_t>& touched) {
  // Clip against the near plane z >= -w (the far side needs no clip: beyond
  // far, every surface depth is nearer and the line is hidden).
  const float da = a.z + a.w, db = b.z + b.w;
  if (da < 0 && db < 0) return;
  if (da < 0) a = glm::mix(a, b, da / (da - db));
  if (db < 0) b = glm::mix(b, a, db / (db - da));
  const glm::vec3 p = ndc_to_window(glm::vec3(a) / a.w, width_, height_);
  const glm::vec3 q = ndc_to_window(glm::vec3(b) / b.w, width_, height_);
  const glm::vec2 d(q.x - p.x, q.y - p.y);
  const float len2 = glm::dot(d, d), len = std::sqrt(len2);
  const float r = 0.5f * style.width_px * pixel_scale_;
  const float dash_px = style.dash_px * pixel_scale_;
  const float reach = r + 1.0f;  // coverage reaches r + 1/2 from the centre line
  if (std::max(p.y, q.y) + reach + 1.0f < float(row0) || std::min(p.y, q.y) - reach - 1.0f > float(row1)) return;
  // Walk the major axis; each column (row) visits a band about the centre line.
  const bool x_major = std::abs(d.x) >= std::abs(d.y);
  const float major0 = x_major ? std::min(p.x, q.x) : std::min(p.y, q.y);
  const float major1 = x_major ? std::max(p.x, q.x) : std::max(p.y, q.y);
  const int size_major = x_major ? width_ : height_, size_minor = x_major ? height_ : width_;
  // Rows are major for a y-major line, minor for an x-major one.
  const int lo_major = x_major ? 0 : row0, hi_major = x_major ? size_major - 1 : row1 - 1;
  const int lo_minor = x_major ? row0 : 0, hi_minor = x_major ? row1 - 1 : size_minor - 1;
  const int m0 = std::max(lo_major, int(std::floor(major0 - reach))), m1 = std::min(hi_major, int(std::ceil(major1 + reach)));
  const float slope = x_major ? (d.x != 0 ? d.y / d.x : 0) : (d.y != 0 ? d.x / d.y : 0);
  const float band = reach * std::sqrt(1 + slope * slope) + 1.0f;
  for (int m = m0; m <= m1; ++m) {
    const float mc = float(m) + 0.5f;
    const float along = std::clamp(mc, major0, major1);
    const float start_major = x_major ? p.x : p.y, start_minor = x_major ? p.y : p.x;
    const float centre = start_minor + (along - start_major) * slope;
    const int n0 = std::max(lo_minor, int(std::floor(centre - band))), n1 = std::min(hi_minor, int(std::ceil(centre + band)));
    for (int n = n0; n <= n1; ++n) {
      const int x = x_major ? m : n, y = x_major ? n : m;
      const glm::vec2 c(float(x) + 0.5f - p.x, float(y) + 0.5f - p.y);
      const float t = len2 > 0 ? std::clamp(glm::dot(c, d) / len2, 0.0f, 1.0f) : 0.0f;
      const float dist = glm::length(c - t * d);
      const float coverage = std::clamp(r + 0.5f - dist, 0.0f, 1.0f);
      if (coverage <= 0) continue;
      const std::size_t i = std::size_t(y) * width_ + x;
      const float line_depth = eye_depth(p.z + t * (q.z - p.z), camera);
      const float surface = offset_depth(x, y, reach);
      const bool visible = line_depth <= eye_depth(surface, camera) * (1.0f + style.depth_tolerance);
      Ink& ink = ink_[i];
      if (ink.visible == 0 && ink.hidden == 0) touched.push_back(static_cast<std::uint32_t>(i));
      if (visible) {
        if (coverage > ink.visible) ink.visible = coverage, ink.visible_object = object;
      } else if (style.hidden_dashed && std::fmod(t * len, 2 * dash_px) < dash_px) {
        if (coverage > ink.hidden) ink.hidden = coverage, ink.hidden_object = object;
      }
    }
  }
}

void OutlinePass::draw_lines(const Scene& scene, const Frame& frame) {
  for (std::uint32_t o = 0; o < scene.objects.size(); ++o) {
    const Object& object = scene.objects[o];
    const OutlineStyle& style = object.outline;
    if (!style.enabled || style.method != OutlineMethod::mesh) continue;
    const Mesh& mesh = scene.meshes[object.mesh];
    // API users may hand over meshes without adjacency: built for this frame then.
    const std::vector<MeshEdge>* edges = &mesh.edges;
    if (edges->empty()) scratch_edges_ = edge_adjacency(mesh), edges = &scratch_edges_;
    face_normals(mesh, normals_);
    const glm::vec3 eye = glm::vec3(glm::inverse(object.model) * glm::vec4(scene.camera.eye, 1.0f));
    front_.resize(mesh.triangles.size());
    if (scene.camera.orthographic) {
      const glm::vec3 view_dir = glm::vec3(glm::inverse(object.model) *
                                           glm::vec4(scene.camera.target - scene.camera.eye, 0.0f));
      for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) front_[f] = faces_direction(normals_, f, view_dir);
    } else {
      for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) front_[f] = faces_eye(mesh, normals_, f, eye);
    }
    const std::uint8_t wanted = (style.silhouette ? kEdgeSilhouette : 0) | (style.crease ? kEdgeCrease : 0) |
                                (style.boundary ? kEdgeBoundary : 0);
    const float cos_threshold = std::cos(glm::radians(style.crease_angle_deg));
    const glm::mat4& mvp = frame.objects[o].mvp;
    for (const MeshEdge& e : *edges) {
      if (!(classify_edge(e, normals_, front_, cos_threshold) & wanted)) continue;
      segments_.push_back({mvp * glm::vec4(mesh.positions[e.v[0]], 1.0f), mvp * glm::vec4(mesh.positions[e.v[1]], 1.0f), o});
    }
  }
  // Bands of rows drawn in parallel: a pixel lies in one band, so no two
  // bands write the same ink, and each band draws the segments in the one
  // order, so every pixel ends as one serial pass would leave it.
  const int bands = (height_ + kBandRows - 1) / kBandRows;
  band_touched_.resize(bands);
  tbb::parallel_for(0, bands, [&](int b) {
    const int row0 = b * kBandRows, row1 = std::min(height_, row0 + kBandRows);
    for (const Segment& s : segments_)
      draw_segment(s.a, s.b, scene.objects[s.object].outline, s.object, scene.camera, row0, row1, band_touched_[b]);
  });
  for (std::vector<std::uint32_t>& t : band_touched_) {
    touched_.insert(touched_.end(), t.begin(), t.end());
    t.clear();
  }
  segments_.clear();
  if (screen_on_)
    screen_.for_each_crossing(scene, frame, depth_, [&](float cx, float cy, std::uint32_t object) {
      splat(cx, cy, scene.objects[object].outline, object);
    });
}

// A line through a crossing between two pixel centres: every pixel within
// reach is covered clamp(w/2 + 1/2 - distance, 0, 1) (the crossings of a
// straight edge lie on it one pixel apart, so the union of these discs is
// the line of width w, as in draw_segment).
void OutlinePass::splat(float cx, float cy, const OutlineStyle& style, std::uint32_t object) {
  const float r = 0.5f * style.width_px * pixel_scale_, reach = r + 0.5f;
  for (int y = std::max(0, int(std::floor(cy - reach))); y <= std::min(height_ - 1, int(std::ceil(cy + reach))); ++y)
    for (int x = std::max(0, int(std::floor(cx - reach))); x <= std::min(width_ - 1, int(std::ceil(cx + reach))); ++x) {
      const float coverage = std::clamp(r + 0.5f - std::hypot(float(x) + 0.5f - cx, float(y) + 0.5f - cy), 0.0f, 1.0f);
      if (coverage <= 0) continue;
      const std::size_t i = std::size_t(y) * width_ + x;
      Ink& ink = ink_[i];
      if (ink.visible == 0 && ink.hidden == 0) touched_.push_back(static_cast<std::uint32_t>(i));
      if (coverage > ink.visible) ink.visible = coverage, ink.visible_object = object;
    }
}

void OutlinePass::draw(const Scene& scene, const Frame& frame, Image& image) {
  draw_lines(scene, frame);
  for (const std::uint32_t i : touched_) {
    Ink& ink = ink_[i];
    glm::vec3& c = image.pixels[i];
    c = glm::mix(c, scene.objects[ink.hidden_object].outline.color, ink.hidden);
    c = glm::mix(c, scene.objects[ink.visible_object].outline.color, ink.visible);
    ink = Ink{};
  }
  touched_.clear();
}

void OutlinePass::draw(const Scene& scene, const Frame& frame, SrgbImage& image) {
  draw_lines(scene, frame);
  const std::array<float, 256>& linear = srgb_decode_table();
  for (const std::uint32_t i : touched_) {
    Ink& ink = ink_[i];
    std::uint8_t* code = image.rgb.data() + 3 * std::size_t(i);
    // Lines blend in linear light, as in the float image.
    glm::vec3 c(linear[code[0]], linear[code[1]], linear[code[2]]);
    c = glm::mix(c, scene.objects[ink.hidden_object].outline.color, ink.hidden);
    c = glm::mix(c, scene.objects[ink.visible_object].outline.color, ink.visible);
    for (int k = 0; k < 3; ++k) code[k] = srgb_encode_8bit(c[k]);
    ink = Ink{};
  }
  touched_.clear();
}

}  // namespace valgus::raster
