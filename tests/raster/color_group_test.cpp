// The colour groups of a tile row (raster/color_group.h): which groups of
// sixteen pixels are coloured, and their colours bit for bit those of
// gouraud_color() per pixel (raster/tile_interpolate.h), on a row of 56
// pixels (a tile at the image's right edge: the last group is partial).
// The other instruction-set copies draw the same pictures (AppSimdLevels).
#include "raster/color_group.h"
#include "raster/tile_interpolate.h"

#include <gtest/gtest.h>

#include <bit>
#include <vector>

namespace valgus::raster {
namespace {

TEST(ColorGroups, PlainGroupsColouredAsGouraudColorDoes) {
  std::vector<TileEntry> entries(3);
  for (int k = 0; k < 3; ++k) {
    TileEntry& e = entries[k];
    e.shading = ShadingMode::gouraud;
    e.plain_color = true;
    // Q r, Q g, Q b, Q: a plane each, Q > 0 over the row.
    for (int c = 0; c < 4; ++c) {
      e.color.c[c] = 0.3f + 0.1f * float(c + k);
      e.color.gx[c] = 0.01f * float(c - k);
      e.color.gy[c] = 0.002f * float(c + 1);
    }
  }
  entries[2].shading = ShadingMode::phong;  // not plain: its group is left to the per-pixel path
  entries[2].plain_color = false;
  constexpr int kWidth = 56, ly = 9;
  std::vector<std::uint32_t> ids(kTileSize + 16, TileBuffers::kEmpty);
  for (int x = 0; x < kWidth; ++x) ids[x] = x % 3 == 0 ? TileBuffers::kEmpty : std::uint32_t(x % 2);
  ids[20] = 2;  // group 1 holds the Phong entry
  for (int x = 0; x < 16; ++x) ids[x] = TileBuffers::kEmpty;  // group 0: background only
  std::vector<float> rgb(3 * (kTileSize + 16), -1.0f);
  EXPECT_EQ(color_groups(entries.data(), ids.data(), kWidth, ly, rgb.data(), false), 0b1101u);  // not group 1
  const auto check = [&](int from) {
    for (int x = from; x < kWidth; ++x) {
      if (ids[x] == TileBuffers::kEmpty) continue;
      const glm::vec3 want = gouraud_color(entries[ids[x]], x, ly);
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(std::bit_cast<std::uint32_t>(rgb[3 * x + c]), std::bit_cast<std::uint32_t>(want[c])) << x << " " << c;
    }
  };
  check(32);
  // With every entry plain (all_plain: no kind check), group 1 too.
  ids[20] = 1;
  EXPECT_EQ(color_groups(entries.data(), ids.data(), kWidth, ly, rgb.data(), true), 0b1111u);
  check(16);
}

}  // namespace
}  // namespace valgus::raster
