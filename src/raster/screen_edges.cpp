#include "raster/screen_edges.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <limits>
#include <cmath>

namespace valgus::raster {
namespace {

bool screen_outlined(const Object& o) { return o.outline.enabled && o.outline.method == OutlineMethod::screen; }

}  // namespace

bool ScreenEdges::begin(const Scene& scene, int width, int height) {
  if (std::none_of(scene.objects.begin(), scene.objects.end(), screen_outlined)) return false;
  width_ = width, height_ = height;
  normal_matrix_.clear(), cos_crease_.clear(), outlined_.clear();
  loosest_cos_ = -2, loosest_jump_ = std::numeric_limits<float>::infinity();
  for (const Object& o : scene.objects) {
    normal_matrix_.push_back(glm::inverseTranspose(glm::mat3(o.model)));
    cos_crease_.push_back(std::cos(glm::radians(o.outline.crease_angle_deg)));
    outlined_.push_back(screen_outlined(o));
    // The loosest thresholds over the screen-outlined objects: a pair that
    // fails both cannot be an edge of any object (see pair_terms).
    if (screen_outlined(o) && o.outline.crease) loosest_cos_ = std::max(loosest_cos_, cos_crease_.back());
    if (screen_outlined(o) && o.outline.silhouette) loosest_jump_ = std::min(loosest_jump_, o.outline.depth_jump);
  }
  object_.resize(std::size_t(width_) * height_);
  for (std::vector<float>& n : normal_) n.resize(object_.size());
  return true;
}

void ScreenEdges::store(const Frame& frame, const TileBuffers& buffers, const TileRect& rect) {
  // Each triangle that won pixels of the tile: its object and world normal,
  // worked out once, then copied to its pixels.
  std::vector<Surface>& entry = entry_surface_.local();
  entry.resize(buffers.entries.size());
  for (std::size_t k = 0; k < buffers.entries.size(); ++k) {
    const TileEntry& e = buffers.entries[k];
    // The object whose vertices hold the triangle's (vertex bases increase
    // along objects_by_vertex).
    const auto next = std::upper_bound(
        frame.objects_by_vertex.begin(), frame.objects_by_vertex.end(), e.vertex[0],
        [&](std::uint32_t v, std::uint32_t object) { return v < frame.objects[object].vertex_base; });
    const auto o = *(next - 1);
    const ObjectFrame& object = frame.objects[o];
    const std::vector<glm::vec3>& p = object.mesh->positions;
    const std::uint32_t base = object.vertex_base;
    const glm::vec3 n = glm::cross(p[e.vertex[1] - base] - p[e.vertex[0] - base], p[e.vertex[2] - base] - p[e.vertex[0] - base]);
    const glm::vec3 world = normal_matrix_[o] * n;
    entry[k] = {glm::normalize(e.back_face ? -world : world), o};
  }
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::uint32_t* id = buffers.id + (y - rect.y0) * kTileSize;
    const std::size_t base = std::size_t(y) * width_ + rect.x0;
    std::uint32_t* object = object_.data() + base;
    float *nx = normal_[0].data() + base, *ny = normal_[1].data() + base, *nz = normal_[2].data() + base;
    for (int x = 0; x < rect.width(); ++x) {
      // The background's normal is never read (pairs inside an object are).
      if (id[x] == TileBuffers::kEmpty) {
        object[x] = kBackground;
        continue;
      }
      const Surface& s = entry[id[x]];
      object[x] = s.object, nx[x] = s.normal.x, ny[x] = s.normal.y, nz[x] = s.normal.z;
    }
  }
}

void ScreenEdges::prepare(const Scene& scene, const Frame& frame) {
  inverse_vp_ = glm::inverse(frame.view_projection);
  eye_ = frame.eye;
  view_dir_ = glm::normalize(scene.camera.target - scene.camera.eye);
  orthographic_ = scene.camera.orthographic;
}

// The world points of row y's pixel centres x0 ... x1 from their window
// depth, h = M (x_ndc, y_ndc, z_ndc, 1) and p = h.xyz / h.w with M the
// inverse view-projection, written out in glm's order of operations
// ((m0 v0 + m1 v1) + (m2 v2 + m3 v3)) so that the points are glm's to the
// bit, over separate arrays (SIMD-wide).
void ScreenEdges::row_points(int y, const std::vector<float>& depth, int x0, int x1,
                             std::vector<float> (&out)[3]) const {
  const glm::mat4& m = inverse_vp_;
  const float ndc_y = 1 - 2 * (float(y) + 0.5f) / float(height_);
  const float* d = depth.data() + std::size_t(y) * width_;
  float *px = out[0].data(), *py = out[1].data(), *pz = out[2].data();
  for (int x = x0; x <= x1; ++x) {
    const float vx = 2 * (float(x) + 0.5f) / float(width_) - 1, vz = 2 * d[x] - 1;
    const float hx = (m[0][0] * vx + m[1][0] * ndc_y) + (m[2][0] * vz + m[3][0]);
    const float hy = (m[0][1] * vx + m[1][1] * ndc_y) + (m[2][1] * vz + m[3][1]);
    const float hz = (m[0][2] * vx + m[1][2] * ndc_y) + (m[2][2] * vz + m[3][2]);
    const float hw = (m[0][3] * vx + m[1][3] * ndc_y) + (m[2][3] * vz + m[3][3]);
    px[x] = hx / hw, py[x] = hy / hw, pz[x] = hz / hw;
  }
}

namespace {

// The plane test's terms for n pairs of pixels k = 0 ... n - 1, pixel a with
// normal na and world point pa, pixel b with nb, pb: whether b's point lies
// off a's tangent plane compares out0 = |n_a . (p_a - p_b)| with the depth
// jump times out1 = |n_a . u| times p_b's distance from the eye, u the unit
// ray direction through p_b (the ray meets a's plane out0 / |n_a . u| from
// p_b); perspective: out1 = |n_a . (p_b - eye)|, orthographic: |p_b - eye|
// |n_a . view_dir|. out2, out3: the same from b to a; out4 = n_a . n_b for
// the crease test. In glm's order of operations (dot: (x x' + y y') + z z'),
// so that each term is what glm computes, on separate arrays that do not
// alias (SIMD-wide). mask = whether the pair may be an edge: different
// objects (oa, ob), or a crease or depth step by the loosest thresholds
// (cos_max, the largest crease cosine; jump_min, the smallest depth jump),
// which every object's own test implies (jump t1 is monotonic in jump for
// t1 >= 0), so the exact per-object test runs only where mask is set.
template <bool kOrthographic>
void pair_terms(int n, const float* __restrict nax, const float* __restrict nay, const float* __restrict naz,
                const float* __restrict nbx, const float* __restrict nby, const float* __restrict nbz,
                const float* __restrict pax, const float* __restrict pay, const float* __restrict paz,
                const float* __restrict pbx, const float* __restrict pby, const float* __restrict pbz, glm::vec3 e,
                glm::vec3 v, const std::uint32_t* __restrict oa, const std::uint32_t* __restrict ob, float cos_max,
                float jump_min, float* __restrict out0, float* __restrict out1, float* __restrict out2,
                float* __restrict out3, float* __restrict out4, std::uint8_t* __restrict mask) {
  auto dot = [](float ax, float ay, float az, float bx, float by, float bz) { return (ax * bx + ay * by) + az * bz; };
  for (int k = 0; k < n; ++k) {
    const float ax = pax[k], ay = pay[k], az = paz[k], bx = pbx[k], by = pby[k], bz = pbz[k];
    const float tax = ax - e.x, tay = ay - e.y, taz = az - e.z, tbx = bx - e.x, tby = by - e.y, tbz = bz - e.z;
    out0[k] = std::abs(dot(nax[k], nay[k], naz[k], ax - bx, ay - by, az - bz));
    out2[k] = std::abs(dot(nbx[k], nby[k], nbz[k], bx - ax, by - ay, bz - az));
    if constexpr (kOrthographic) {
      out1[k] = std::sqrt(dot(tbx, tby, tbz, tbx, tby, tbz)) * std::abs(dot(nax[k], nay[k], naz[k], v.x, v.y, v.z));
      out3[k] = std::sqrt(dot(tax, tay, taz, tax, tay, taz)) * std::abs(dot(nbx[k], nby[k], nbz[k], v.x, v.y, v.z));
    } else {
      out1[k] = std::abs(dot(nax[k], nay[k], naz[k], tbx, tby, tbz));
      out3[k] = std::abs(dot(nbx[k], nby[k], nbz[k], tax, tay, taz));
    }
    out4[k] = dot(nax[k], nay[k], naz[k], nbx[k], nby[k], nbz[k]);
    mask[k] = (oa[k] != ob[k]) | (out4[k] < cos_max) | ((out0[k] > jump_min * out1[k]) & (out2[k] > jump_min * out3[k]));
  }
}

}  // namespace

void ScreenEdges::find(const Scene& scene, const std::vector<float>& depth, int row0, int row1,
                       Scratch& scratch) const {
  scratch.crossings.clear();
  if (row0 >= row1) return;
  for (int r = 0; r < 2; ++r)
    for (std::vector<float>& p : scratch.point[r]) p.resize(width_);
  for (int k = 0; k < 5; ++k) scratch.right[k].resize(width_), scratch.down[k].resize(width_);
  scratch.right_mask.resize(width_), scratch.down_mask.resize(width_);
  // Each row's span of surface pixels [lo, hi] (lo > hi: none); only pairs
  // inside spans need the plane test.
  auto span = [&](int y, int& lo, int& hi) {
    const std::uint32_t* o = object_.data() + std::size_t(y) * width_;
    lo = 0, hi = width_ - 1;
    while (lo < width_ && o[lo] == kBackground) ++lo;
    while (hi >= lo && o[hi] == kBackground) --hi;
    if (lo == width_) hi = -1;
  };
  int slot = 0;  // which of scratch.point holds row y
  int lo = 0, hi = -1;
  span(row0, lo, hi);
  if (lo <= hi) row_points(row0, depth, lo, hi, scratch.point[slot]);
  float* const right[5] = {scratch.right[0].data(), scratch.right[1].data(), scratch.right[2].data(),
                           scratch.right[3].data(), scratch.right[4].data()};
  float* const down[5] = {scratch.down[0].data(), scratch.down[1].data(), scratch.down[2].data(),
                          scratch.down[3].data(), scratch.down[4].data()};
  for (int y = row0; y < row1; ++y) {
    const bool below = y + 1 < height_;
    int lo_below = 0, hi_below = -1;
    if (below) {
      span(y + 1, lo_below, hi_below);
      if (lo_below <= hi_below) row_points(y + 1, depth, lo_below, hi_below, scratch.point[1 - slot]);
    }
    const std::size_t base = std::size_t(y) * width_;
    const float* const p0[3] = {scratch.point[slot][0].data(), scratch.point[slot][1].data(),
                                scratch.point[slot][2].data()};
    const float* const p1[3] = {scratch.point[1 - slot][0].data(), scratch.point[1 - slot][1].data(),
                                scratch.point[1 - slot][2].data()};
    // Plane-test terms of the pairs inside the spans (pair x: pixel x with x + 1, or with x below).
    auto terms = [&](int x0, int x1, bool to_right, float* const (&out)[5], std::uint8_t* mask) {
      if (x0 > x1) return;
      const float* const pa[3] = {p0[0] + x0, p0[1] + x0, p0[2] + x0};
      const float* const pb[3] = {(to_right ? p0[0] + 1 : p1[0]) + x0, (to_right ? p0[1] + 1 : p1[1]) + x0,
                                  (to_right ? p0[2] + 1 : p1[2]) + x0};
      float* const o[5] = {out[0] + x0, out[1] + x0, out[2] + x0, out[3] + x0, out[4] + x0};
      const std::size_t a = base + x0, b = a + (to_right ? 1 : width_);
      const float *nx = normal_[0].data(), *ny = normal_[1].data(), *nz = normal_[2].data();
      (orthographic_ ? pair_terms<true> : pair_terms<false>)(
          x1 - x0 + 1, nx + a, ny + a, nz + a, nx + b, ny + b, nz + b, pa[0], pa[1], pa[2], pb[0], pb[1], pb[2], eye_,
          view_dir_, object_.data() + a, object_.data() + b, loosest_cos_, loosest_jump_, o[0], o[1], o[2], o[3],
          o[4], mask + x0);
    };
    // Which pairs of the scanned pixels [x0, x1] may be edges: those
    // between different objects (or an object and the background), and
    // inside both spans also those that pass the loosest thresholds.
    const int x0 = std::max(0, std::min(lo, below ? lo_below : lo) - 1);
    const int x1 = std::min(width_ - 1, std::max(hi, below ? hi_below : hi));
    {
      const std::uint32_t* o = object_.data() + base;
      std::uint8_t *rm = scratch.right_mask.data(), *dm = scratch.down_mask.data();
      for (int x = x0; x <= std::min(x1, width_ - 2); ++x) rm[x] = o[x] != o[x + 1];
      if (x1 == width_ - 1 && x0 <= x1) rm[x1] = 0;  // no right neighbour
      if (below)
        for (int x = x0; x <= x1; ++x) dm[x] = o[x] != o[x + width_];
      else
        for (int x = x0; x <= x1; ++x) dm[x] = 0;
    }
    terms(lo, hi - 1, true, right, scratch.right_mask.data());
    if (below) terms(std::max(lo, lo_below), std::min(hi, hi_below), false, down, scratch.down_mask.data());
    // The pairs, in raster order; both background is no edge. A pair inside
    // one object: a crease or a depth step (each pixel's plane misses the
    // other's point); between objects or against the background: the
    // nearer side's silhouette.
    auto crossing = [&](std::size_t i, std::size_t j, const float* const (&t)[5], int x, float cx, float cy) {
      const std::uint32_t oa = object_[i], ob = object_[j];
      if ((oa & ob) == kBackground) return;
      if (oa == ob) {
        if (!outlined_[oa]) return;
        const OutlineStyle& s = scene.objects[oa].outline;
        if ((s.crease && t[4][x] < cos_crease_[oa]) ||
            (s.silhouette && t[0][x] > s.depth_jump * t[1][x] && t[2][x] > s.depth_jump * t[3][x]))
          scratch.crossings.push_back({cx, cy, oa});
        return;
      }
      const std::uint32_t owner = ob == kBackground || (oa != kBackground && depth[i] <= depth[j]) ? oa : ob;
      if (outlined_[owner] && scene.objects[owner].outline.silhouette) scratch.crossings.push_back({cx, cy, owner});
    };
    const std::uint8_t *right_mask = scratch.right_mask.data(), *down_mask = scratch.down_mask.data();
    for (int x = x0; x <= x1; ++x) {
      if (!(right_mask[x] | down_mask[x])) continue;
      const std::size_t i = base + x;
      if (right_mask[x]) crossing(i, i + 1, right, x, float(x) + 1.0f, float(y) + 0.5f);
      if (down_mask[x]) crossing(i, i + width_, down, x, float(x) + 0.5f, float(y) + 1.0f);
    }
    slot = 1 - slot, lo = lo_below, hi = hi_below;
  }
}

}  // namespace valgus::raster
