// The SIMD triangle-setup kernel against the scalar rules it must
// reproduce, decided here one triangle at a time with the exact 64-bit edge
// functions: culling, the pixel box, the small-triangle centre test, and
// which triangles go back to the scalar path (those with a vertex outside
// the view volume, whose x the vertex stage sets to kOutsideX, and those
// too large for 32-bit edge functions).
#include "raster/setup_block.h"
#include "raster/transform.h"
#include "shading/simd_level.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace valgus::raster {

void setup_block_avx512(SetupBlock&);
void setup_block_avx2(SetupBlock&);
void setup_block_baseline(SetupBlock&);

namespace {

constexpr int kWidth = 100, kHeight = 80;

struct Expected {
  std::uint32_t offset;
  bool scalar;
  PixelBox box;
};

bool any_centre_covered(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, const PixelBox& box) {
  const ScreenVertex* v[3] = {&a, &b, &c};
  for (int y = box.min_y; y <= box.max_y; ++y)
    for (int x = box.min_x; x <= box.max_x; ++x) {
      const std::int64_t px = std::int64_t(x) * kSubpixel + kSubpixel / 2, py = std::int64_t(y) * kSubpixel + kSubpixel / 2;
      bool in = true;
      for (int k = 0; k < 3; ++k) {
        const ScreenVertex& p = *v[(k + 1) % 3];
        const ScreenVertex& q = *v[(k + 2) % 3];
        in &= edge_function(p.x, p.y, q.x, q.y, px, py) + fill_rule_bias(p.x, p.y, q.x, q.y) >= 0;
      }
      if (in) return true;
    }
  return false;
}

// Multisampled, the box is every pixel whose closed square [i, i + 1] meets
// the vertices' bounds [lo, hi], found here by testing each candidate pixel.
PixelBox meeting_box(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
  const auto range = [](std::int32_t lo, std::int32_t hi, int size, int& first, int& last) {
    first = size, last = -1;
    for (int i = 0; i < size; ++i)
      if (std::int64_t(i) * kSubpixel <= hi && std::int64_t(i + 1) * kSubpixel >= lo) first = std::min(first, i), last = i;
  };
  PixelBox box;
  range(std::min({a.x, b.x, c.x}), std::max({a.x, b.x, c.x}), kWidth, box.min_x, box.max_x);
  range(std::min({a.y, b.y, c.y}), std::max({a.y, b.y, c.y}), kHeight, box.min_y, box.max_y);
  return box;
}

std::vector<Expected> reference(const std::vector<glm::uvec3>& tris, const std::vector<ScreenVertex>& screen,
                                bool cull_back, bool multisample, int* small_culled = nullptr) {
  std::vector<Expected> out;
  for (std::uint32_t i = 0; i < tris.size(); ++i) {
    const ScreenVertex &a = screen[tris[i].x], &b = screen[tris[i].y], &c = screen[tris[i].z];
    // A vertex outside the view volume: the scalar path culls or clips.
    if (a.outcode() | b.outcode() | c.outcode()) {
      out.push_back({i, true, {}});
      continue;
    }
    const std::int64_t span_x = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
    const std::int64_t span_y = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
    if (span_x >= 128 * kSubpixel || span_y >= 128 * kSubpixel) {
      out.push_back({i, true, {}});
      continue;
    }
    const std::int64_t area = edge_function(a.x, a.y, b.x, b.y, c.x, c.y);
    if (area == 0 || (area < 0 && cull_back)) continue;
    const PixelBox box = multisample ? meeting_box(a, b, c) : pixel_box(a, b, c, kWidth, kHeight);
    if (box.empty()) continue;
    const bool small = !multisample && span_x < 2 * kSubpixel && span_y < 2 * kSubpixel;
    if (small && !any_centre_covered(a, area < 0 ? c : b, area < 0 ? b : c, box)) {
      if (small_culled) ++*small_culled;
      continue;
    }
    out.push_back({i, false, box});
  }
  return out;
}

// Vertices from sub-pixel to beyond-128-pixel spacing, some outside a clip
// plane, some on pixel centres and shared edges, so that every rule is hit.
void random_mesh(unsigned seed, std::vector<glm::uvec3>& tris, std::vector<ScreenVertex>& screen) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coin(0, 99);
  for (int i = 0; i < 3000; ++i) {
    const int scale = std::vector<int>{1, 3, 40, 100, 200, 400, 4000, 60000}[coin(rng) % 8];
    std::uniform_int_distribution<int> around(-scale, scale);
    const int cx = std::uniform_int_distribution<int>(-20 * kSubpixel, (kWidth + 20) * kSubpixel)(rng);
    const int cy = std::uniform_int_distribution<int>(-20 * kSubpixel, (kHeight + 20) * kSubpixel)(rng);
    for (int k = 0; k < 3; ++k) {
      ScreenVertex v{cx + around(rng), cy + around(rng), 0.5f, 1.0f};
      if (coin(rng) < 10) v.x = v.x / kSubpixel * kSubpixel + kSubpixel / 2;  // on a centre
      if (coin(rng) < 4) v.y = 1 << (coin(rng) % 6), v.x = kOutsideX;  // as the vertex stage marks it
      screen.push_back(v);
    }
    const auto base = static_cast<unsigned>(screen.size() - 3);
    tris.push_back({base, base + 1, base + 2});
    if (coin(rng) < 20) tris.push_back({base, base + 2, base + 1});  // its back face
    if (coin(rng) < 10) tris.push_back({base, base, base + 1});      // degenerate
  }
}

void expect_kernel_matches(void (*kernel)(SetupBlock&)) {
  std::vector<glm::uvec3> tris;
  std::vector<ScreenVertex> screen;
  random_mesh(5, tris, screen);
  for (bool multisample : {false, true})
  for (bool cull_back : {true, false}) {
    int small_culled = 0;
    const std::vector<Expected> expected = reference(tris, screen, cull_back, multisample, &small_culled);
    std::vector<Expected> got;
    for (std::size_t first = 0; first < tris.size(); first += kSetupBlock) {
      std::vector<std::uint32_t> offset(kSetupBlock + 16);
      std::vector<std::int32_t> x0(kSetupBlock + 16), y0(kSetupBlock + 16), x1(kSetupBlock + 16), y1(kSetupBlock + 16);
      SetupBlock b{tris.data() + first, static_cast<int>(std::min<std::size_t>(kSetupBlock, tris.size() - first)),
                   screen.data(), kWidth, kHeight, cull_back, multisample, offset.data(), x0.data(), y0.data(), x1.data(), y1.data(),
                   0, 0};
      kernel(b);
      ASSERT_GT(b.processed, b.count - 16);
      for (int k = 0; k < b.kept; ++k) {
        const std::uint32_t j = offset[k];
        got.push_back({static_cast<std::uint32_t>(first + j), x0[j] == kScalarPath, {x0[j], y0[j], x1[j], y1[j]}});
      }
      // The rest of the block is the caller's: decide it as the reference does.
      std::vector<glm::uvec3> rest(tris.begin() + first + b.processed, tris.begin() + first + b.count);
      for (const Expected& e : reference(rest, screen, cull_back, multisample))
        got.push_back({static_cast<std::uint32_t>(first + b.processed + e.offset), e.scalar, e.box});
    }
    ASSERT_EQ(got.size(), expected.size()) << "cull_back " << cull_back << " multisample " << multisample;
    int scalar = 0, small_kept = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].offset, expected[i].offset) << i;
      ASSERT_EQ(got[i].scalar, expected[i].scalar) << "triangle " << got[i].offset;
      scalar += got[i].scalar;
      if (got[i].scalar) continue;
      const PixelBox &g = got[i].box, &e = expected[i].box;
      EXPECT_EQ(g.min_x, e.min_x) << got[i].offset;
      EXPECT_EQ(g.min_y, e.min_y) << got[i].offset;
      EXPECT_EQ(g.max_x, e.max_x) << got[i].offset;
      EXPECT_EQ(g.max_y, e.max_y) << got[i].offset;
      small_kept += g.max_x - g.min_x <= 1 && g.max_y - g.min_y <= 1;
    }
    // The mesh exercises every path.
    EXPECT_GT(scalar, 100);
    EXPECT_GT(small_kept, 40);
    if (multisample)
      EXPECT_EQ(small_culled, 0);  // no centre test: the rasterizer tests the samples
    else
      EXPECT_GT(small_culled, 40);
    EXPECT_LT(expected.size(), tris.size() * 9 / 10);
  }
}

TEST(RasterSetupBlock, BaselineKernelMakesTheScalarDecisions) { expect_kernel_matches(setup_block_baseline); }

TEST(RasterSetupBlock, Avx2KernelMakesTheScalarDecisions) {
  if (shading::simd_level() < shading::SimdLevel::avx2) GTEST_SKIP() << "no AVX2";
  expect_kernel_matches(setup_block_avx2);
}

TEST(RasterSetupBlock, Avx512KernelMakesTheScalarDecisions) {
  if (shading::simd_level() < shading::SimdLevel::avx512) GTEST_SKIP() << "no AVX-512";
  expect_kernel_matches(setup_block_avx512);
}

}  // namespace
}  // namespace valgus::raster
