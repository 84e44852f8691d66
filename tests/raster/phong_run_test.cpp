// The Phong run kernel (raster/phong_run.h) with normalize_normals gives, bit for bit, what one
// barycentrics(), interpolate() and glm::normalize() per pixel give (those
// are checked against a ray cast in interpolation_test.cpp): random planes,
// clipped and unclipped entries, back faces, runs of 1 to 40 pixels and
// ones that start anywhere in the tile row; and the texture inputs of a
// run (interpolate_texture_run) likewise. The other instruction-set
// copies draw the same pictures (AppSimdLevels).
#include "raster/phong_run.h"
#include "raster/tile_interpolate.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

namespace valgus::raster {
namespace {

// count random vertex positions within +-spread and normals, not of unit
// length (the kernel normalises).
void random_vertices(std::mt19937& rng, int count, float spread, std::vector<glm::vec3>& positions,
                     std::vector<glm::vec3>& normals) {
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < count; ++i) {
    positions.emplace_back(spread * u(rng), spread * u(rng), spread * u(rng));
    normals.emplace_back(u(rng), u(rng), 1 + u(rng));
  }
}

// A tangent's handedness, +1 or -1.
float trial_sign(int i) { return i % 2 == 0 ? 1.0f : -1.0f; }

TEST(PhongRun, SameBitsAsThePerPixelFunctions) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-1, 1), positive(0.1f, 1);
  std::vector<glm::vec3> positions, normals;
  random_vertices(rng, 30, 3, positions, normals);
  int checked = 0, clipped = 0, back = 0;
  for (int trial = 0; trial < 400; ++trial) {
    TileEntry e{};
    e.shading = ShadingMode::phong;
    e.back_face = trial % 3 == 0;
    for (std::uint32_t& v : e.vertex) v = rng() % positions.size();
    // Planes positive over the run (inside the triangle): c > 0, small steps.
    for (int k = 0; k < 3; ++k) {
      e.planes.c[k] = positive(rng);
      e.planes.gx[k] = 0.004f * u(rng);
      e.planes.gy[k] = 0.004f * u(rng);
    }
    ClipBary bary{};
    if (trial % 4 == 1) {
      for (glm::vec3& row : bary) row = glm::vec3(positive(rng), positive(rng), positive(rng)) / 3.0f;
      e.bary = &bary;
    }
    const int dx = int(rng() % kTileSize), dy = int(rng() % kTileSize);
    const int count = 1 + int(rng() % std::min(40, kTileSize - dx));
    const PhongRun run{&e.planes, e.bary, e.vertex, e.back_face, dx, dy, count, 0};
    const std::size_t cap = shading::round_up_to_batch(count);
    std::vector<float> px(cap), py(cap), pz(cap), nx(cap), ny(cap), nz(cap);
    interpolate_phong_runs(&run, 1, positions.data(), normals.data(), px.data(), py.data(), pz.data(), nx.data(),
                           ny.data(), nz.data());
    normalize_normals(nx.data(), ny.data(), nz.data(), count);
    for (int j = 0; j < count; ++j) {
      const glm::vec3 b = barycentrics(e, dx + j, dy);
      const glm::vec3 p = interpolate(positions, e.vertex, b);
      const glm::vec3 n = interpolate(normals, e.vertex, b), want_n = glm::normalize(e.back_face ? -n : n);
      const float got[6] = {px[j], py[j], pz[j], nx[j], ny[j], nz[j]};
      const float want[6] = {p.x, p.y, p.z, want_n.x, want_n.y, want_n.z};
      for (int c = 0; c < 6; ++c)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(got[c]), std::bit_cast<std::uint32_t>(want[c]))
            << "trial " << trial << " pixel " << j << " component " << c << ": " << got[c] << " vs " << want[c];
      ++checked;
    }
    clipped += e.bary != nullptr;
    back += e.back_face;
  }
  EXPECT_GT(checked, 4000);
  EXPECT_GT(clipped, 50);
  EXPECT_GT(back, 50);
}

// The texture inputs of a run: each pixel's UVs of the sets read, their
// differences to the next centres along x and y, COLOR_0 and the tangent,
// bit for bit what interpolate() at barycentrics() gives (textured_pixel's
// per-pixel textured_point has the same operations); a set not read is
// not written.
TEST(PhongRun, TextureRunGivesThePerPixelValues) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1, 1), positive(0.1f, 1);
  constexpr int kVertices = 20;
  std::vector<glm::vec2> uv0, uv1;
  std::vector<glm::vec4> colors, tangents;
  for (int i = 0; i < kVertices; ++i) {
    uv0.emplace_back(3 * u(rng), 3 * u(rng)), uv1.emplace_back(u(rng), 5 * u(rng));
    colors.emplace_back(positive(rng), positive(rng), positive(rng), positive(rng));
    tangents.emplace_back(u(rng), u(rng), u(rng), trial_sign(i));
  }
  int checked = 0, clipped = 0, second = 0;
  for (int trial = 0; trial < 300; ++trial) {
    TileEntry e{};
    for (std::uint32_t& v : e.vertex) v = rng() % kVertices;
    for (int k = 0; k < 3; ++k)
      e.planes.c[k] = positive(rng), e.planes.gx[k] = 0.004f * u(rng), e.planes.gy[k] = 0.004f * u(rng);
    ClipBary bary{};
    if (trial % 4 == 1) {
      for (glm::vec3& row : bary) row = glm::vec3(positive(rng), positive(rng), positive(rng)) / 3.0f;
      e.bary = &bary;
    }
    const bool with_uv1 = trial % 3 == 0;
    const int dx = int(rng() % kTileSize), dy = int(rng() % kTileSize);
    const int count = 1 + int(rng() % std::min(40, kTileSize - dx));
    const PhongRun run{&e.planes, e.bary, e.vertex, false, dx, dy, count, 0};
    const std::size_t cap = shading::round_up_to_batch(count);
    std::vector<float> arrays[20];
    for (auto& a : arrays) a.assign(cap, -7.0f);
    TextureRunArrays out;
    for (int k = 0; k < 12; ++k) out.uv[k / 6][k % 6] = arrays[k].data();
    for (int c = 0; c < 4; ++c) out.color[c] = arrays[12 + c].data(), out.tangent[c] = arrays[16 + c].data();
    const glm::vec2* const uv[2] = {uv0.data(), with_uv1 ? uv1.data() : nullptr};
    interpolate_texture_run(run, uv, colors.data(), tangents.data(), out);
    const auto same = [&](float got, float want, int j, const char* what) {
      ASSERT_EQ(std::bit_cast<std::uint32_t>(got), std::bit_cast<std::uint32_t>(want))
          << "trial " << trial << " pixel " << j << " " << what << ": " << got << " vs " << want;
    };
    for (int j = 0; j < count; ++j) {
      const glm::vec3 b = barycentrics(e, dx + j, dy), b_dx = barycentrics(e, dx + j + 1, dy),
                      b_dy = barycentrics(e, dx + j, dy + 1);
      for (int set = 0; set < 2; ++set) {
        if (set == 1 && !with_uv1) {
          for (int k = 0; k < 6; ++k) same(out.uv[1][k][j], -7.0f, j, "untouched uv1");
          continue;
        }
        const std::vector<glm::vec2>& t = set == 0 ? uv0 : uv1;
        const glm::vec2 at = interpolate(t, e.vertex, b);
        const glm::vec2 d_x = interpolate(t, e.vertex, b_dx) - at, d_y = interpolate(t, e.vertex, b_dy) - at;
        const float want[6] = {at.x, at.y, d_x.x, d_x.y, d_y.x, d_y.y};
        for (int k = 0; k < 6; ++k) same(out.uv[set][k][j], want[k], j, "uv");
      }
      const glm::vec4 color = interpolate(colors, e.vertex, b), tangent = interpolate(tangents, e.vertex, b);
      for (int c = 0; c < 4; ++c) same(out.color[c][j], color[c], j, "colour"), same(out.tangent[c][j], tangent[c], j, "tangent");
      ++checked;
    }
    clipped += e.bary != nullptr;
    second += with_uv1;
  }
  EXPECT_GT(checked, 3000);
  EXPECT_GT(clipped, 50);
  EXPECT_GT(second, 50);
}

// Several runs in one call, packed one after another as the resolve packs
// them (each run's vector tail written over by the next): every pixel is
// what the run gives alone, so no run's tail clobbers an earlier run.
TEST(PhongRun, RunsOfOneCallLandAtTheirOwnPlaces) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1), positive(0.1f, 1);
  std::vector<glm::vec3> positions, normals;
  random_vertices(rng, 12, 2, positions, normals);
  constexpr int kRuns = 40;
  std::vector<TileEntry> entries(kRuns);
  std::vector<PhongRun> runs;
  int total = 0;
  for (int r = 0; r < kRuns; ++r) {
    TileEntry& e = entries[r];
    e.back_face = r % 2 == 1;
    for (std::uint32_t& v : e.vertex) v = rng() % positions.size();
    for (int k = 0; k < 3; ++k)
      e.planes.c[k] = positive(rng), e.planes.gx[k] = 0.004f * u(rng), e.planes.gy[k] = 0.004f * u(rng);
    const int count = 1 + r % 5, dx = int(rng() % (kTileSize - 8)), dy = int(rng() % kTileSize);
    runs.push_back({&e.planes, nullptr, e.vertex, e.back_face, dx, dy, count, total});
    total += count;
  }
  const std::size_t cap = shading::round_up_to_batch(total) + 16;
  std::vector<float> all[6];
  for (auto& a : all) a.assign(cap, 0.0f);
  interpolate_phong_runs(runs.data(), runs.size(), positions.data(), normals.data(), all[0].data(), all[1].data(),
                         all[2].data(), all[3].data(), all[4].data(), all[5].data());
  for (const PhongRun& run : runs) {
    std::vector<float> one[6];
    for (auto& a : one) a.assign(shading::round_up_to_batch(run.count) + 16, 0.0f);
    PhongRun alone = run;
    alone.first = 0;
    interpolate_phong_runs(&alone, 1, positions.data(), normals.data(), one[0].data(), one[1].data(), one[2].data(),
                           one[3].data(), one[4].data(), one[5].data());
    for (int j = 0; j < run.count; ++j)
      for (int c = 0; c < 6; ++c)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(all[c][run.first + j]), std::bit_cast<std::uint32_t>(one[c][j]))
            << "run at " << run.first << " pixel " << j << " component " << c;
  }
}

// Unit normals of vectors whose lengths are known: (3, 4, 0) k, (1, 2, 2) k
// and (2, 3, 6) k have lengths 5 k, 3 k and 7 k; 37 of them, so that a last
// partial vector is normalised too.
TEST(PhongRun, NormalizeNormalsGivesTheUnitVectors) {
  const float triples[3][3] = {{3, 4, 0}, {1, 2, 2}, {2, 3, 6}};
  const float lengths[3] = {5, 3, 7};
  const int count = 37;
  const std::size_t cap = shading::round_up_to_batch(count);
  std::vector<float> nx(cap, 1.0f), ny(cap, 1.0f), nz(cap, 1.0f);
  for (int i = 0; i < count; ++i) {
    const float k = 0.25f * float(1 + i);
    nx[i] = triples[i % 3][0] * k, ny[i] = triples[i % 3][1] * k, nz[i] = triples[i % 3][2] * k;
  }
  normalize_normals(nx.data(), ny.data(), nz.data(), count);
  for (int i = 0; i < count; ++i) {
    const float* t = triples[i % 3];
    EXPECT_NEAR(nx[i], t[0] / lengths[i % 3], 2e-7f) << i;
    EXPECT_NEAR(ny[i], t[1] / lengths[i % 3], 2e-7f) << i;
    EXPECT_NEAR(nz[i], t[2] / lengths[i % 3], 2e-7f) << i;
  }
}

}  // namespace
}  // namespace valgus::raster
