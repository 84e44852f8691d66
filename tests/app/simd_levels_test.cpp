// Every kernel copy (baseline, AVX2, AVX-512: vertex stage, setup,
// rasterizer, lighting, shadow-map lookups, sRGB encoding) renders the same
// picture (examples/shadow-maps: a directional and a spot map;
// point-light-cube-map: a point light's cube, its shadows across faces). The
// integer and depth paths must agree exactly; lighting may differ by one
// code where a fused multiply-add rounds once instead of twice.
#include "app/cli.h"
#include "shading/simd_level.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace valgus {
namespace {

namespace fs = std::filesystem;

// `scene`: a path under the source folder, without ".json".
std::string render_ppm(const std::string& scene, const std::string& level, const fs::path& dir) {
  const fs::path out = dir / (fs::path(scene).filename().string() + "-" + level + ".ppm");
  const testing::CommandResult r = testing::run_shell("VALGUS_SIMD=" + level + " " + std::string(VALGUS_BINARY) +
                                                      " render " + testing::shell_quote(testing::source_path(scene + ".json")) +
                                                      " -o " + testing::shell_quote(out.string()) + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  return testing::read_bytes(out);
}

TEST(AppSimdLevels, EveryKernelCopyDrawsTheSamePicture) {
  const fs::path dir = testing::temp_dir("simd-levels");
  const bool avx2 = shading::simd_level() >= shading::SimdLevel::avx2;
  const bool avx512 = shading::simd_level() >= shading::SimdLevel::avx512;
  // The spheres cut into each other in 4-pixel triangles, so visibility
  // depends on the small-triangle rasterizer's depths.
  // examples/microfacet: gltf-pbr through the lighting kernel's lanes.
  for (const char* scene : {"examples/demo", "examples/gouraud", "examples/flat", "examples/spot", "examples/near-plane",
                            "examples/overlap", "examples/shadow-maps", "examples/microfacet",
                            "tests/data/interpenetrating-spheres", "tests/data/point-light-cube-map"}) {
    const std::string base = render_ppm(scene, "baseline", dir);
    ASSERT_GT(base.size(), 1000u) << scene;
    for (const char* level : {"avx2", "avx512"}) {
      if ((level == std::string("avx2") && !avx2) || (level == std::string("avx512") && !avx512)) continue;
      const std::string other = render_ppm(scene, level, dir);
      ASSERT_EQ(other.size(), base.size()) << scene << " " << level;
      std::size_t differing = 0;
      int worst = 0;
      for (std::size_t i = 0; i < base.size(); ++i) {
        const int d = std::abs(int(static_cast<unsigned char>(base[i])) - int(static_cast<unsigned char>(other[i])));
        differing += d != 0;
        worst = std::max(worst, d);
      }
      EXPECT_LE(worst, 1) << scene << " " << level;
      EXPECT_LE(differing, base.size() / 10000) << scene << " " << level;
    }
    if (avx2 && avx512) EXPECT_EQ(render_ppm(scene, "avx2", dir), render_ppm(scene, "avx512", dir)) << scene;
  }
}

}  // namespace
}  // namespace valgus
