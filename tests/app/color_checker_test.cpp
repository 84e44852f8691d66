// `valgus color checker`: the chart's halves against BabelColor's published
// sRGB, the ΔE2000 table and JSON, and bad input.
#include "app/cli.h"

#include <valgus/color/colorchecker.h>
#include <valgus/image.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

namespace valgus {
namespace {

using testing::run_valgus;

glm::ivec3 code_at(const Image& image, int x, int y) {
  const glm::vec3 v = image.at(x, y);
  auto code = [](float linear) { return static_cast<int>(std::lround(srgb_encode(linear) * 255)); };
  return {code(v.x), code(v.y), code(v.z)};
}

glm::ivec3 published(const ColorCheckerPatch& p) {
  return {std::lround(p.srgb_8bit.x), std::lround(p.srgb_8bit.y), std::lround(p.srgb_8bit.z)};
}

// The documented layout: patch k's top-left corner is at
// (24 + 168·(k mod 6), 64 + 212·⌊k/6⌋); it is 150 px square, the left half
// x in [0, 75) computed, the right half [75, 150) published.
glm::ivec2 corner(int k) { return {24 + 168 * (k % 6), 64 + 212 * (k / 6)}; }

struct Chart {
  Image image;
  std::string output;
};

Chart run_checker(const std::string& test, const std::string& args) {
  const std::string png = (testing::temp_dir(test) / "checker.png").string();
  const auto r = run_valgus("color checker -o " + png + " " + args);
  EXPECT_EQ(r.status, 0) << r.output;
  return {read_png(png), r.output};
}

// Under D65 both halves show BabelColor's values: the published half
// exactly (its rounded 8-bit codes, ±1 for the PNG round trip), the computed
// half within one code, because the colour module's ColorChecker test holds
// the unrounded computed sRGB within 0.25 of a code of the published one.
TEST(ColorCheckerCommand, HalvesMatchThePublishedSrgbUnderD65) {
  const Chart chart = run_checker("checker-d65", "");
  ASSERT_EQ(chart.image.width, 1038);
  ASSERT_EQ(chart.image.height, 918);
  const auto& patches = colorchecker_patches();
  for (int k = 0; k < 24; ++k) {
    const glm::ivec2 c = corner(k);
    const glm::ivec3 want = published(patches[k]);
    // Centre and corners of each half: the halves are uniform.
    for (const glm::ivec2& at : {c + glm::ivec2(37, 75), c, c + glm::ivec2(74, 149)}) {
      const glm::ivec3 left = code_at(chart.image, at.x, at.y);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(left[i], want[i], 1) << patches[k].name << " computed, channel " << i;
    }
    for (const glm::ivec2& at : {c + glm::ivec2(112, 75), c + glm::ivec2(75, 0), c + glm::ivec2(149, 149)}) {
      const glm::ivec3 right = code_at(chart.image, at.x, at.y);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(right[i], want[i], 1) << patches[k].name << " published, channel " << i;
    }
  }
}

// ΔE2000 under D65 from the JSON: small for every patch. A quarter code in
// every channel moves CIELAB by at most about 0.12 ΔL* (measured at the
// darkest patch, black 2), so 0.25 bounds it with room for mixed signs.
TEST(ColorCheckerCommand, JsonReportsDeltaEPerPatch) {
  const Chart chart = run_checker("checker-json", "--json");
  const auto doc = nlohmann::json::parse(chart.output);
  EXPECT_EQ(doc["illuminant"], "D65");
  EXPECT_EQ(doc["observer"], "CIE 1931 2°");
  ASSERT_EQ(doc["patches"].size(), 24u);
  double sum = 0, max = 0;
  for (int k = 0; k < 24; ++k) {
    const auto& p = doc["patches"][k];
    EXPECT_EQ(p["number"], k + 1);
    EXPECT_EQ(p["name"], colorchecker_patches()[k].name);
    const double de = p["delta_e_2000"];
    EXPECT_GE(de, 0);
    EXPECT_LT(de, 0.25) << p["name"];
    sum += de;
    max = std::max(max, de);
    EXPECT_EQ(p["in_gamut"], k != 17) << p["name"];  // only cyan is outside sRGB
  }
  EXPECT_NEAR(doc["delta_e_2000_mean"].get<double>(), sum / 24, 1e-12);
  EXPECT_DOUBLE_EQ(doc["delta_e_2000_max"].get<double>(), max);
}

// The text table: 24 rows "n  name  R G B  R G B  yes|no  ΔE", then the mean
// and max, which agree with the rows (printed to 4 decimals).
TEST(ColorCheckerCommand, TableParses) {
  const Chart chart = run_checker("checker-table", "--illuminant A");
  std::istringstream in(chart.output);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ColorChecker (BabelColor Avg.) under A, CIE 1931 2° observer; sRGB clipped");
  std::getline(in, line);  // column heads
  double sum = 0, max = 0;
  for (int k = 1; k <= 24; ++k) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream row(line);
    int number;
    row >> number;
    EXPECT_EQ(number, k) << line;
    const double de = std::stod(line.substr(line.find_last_of(' ') + 1));
    sum += de;
    max = std::max(max, de);
  }
  ASSERT_TRUE(std::getline(in, line));
  double mean_printed, max_printed;
  ASSERT_EQ(std::sscanf(line.c_str(), "mean ΔE2000 %lf, max %lf", &mean_printed, &max_printed), 2) << line;
  EXPECT_NEAR(mean_printed, sum / 24, 1e-4);
  EXPECT_NEAR(max_printed, max, 1e-9);
}

// Under A the computed half changes (the illuminant is used) while the
// neutral patches, spectrally flat within a few percent, stay neutral after
// the Bradford adaptation of A's white to D65: channels within 3 codes.
TEST(ColorCheckerCommand, OtherIlluminantsChangeTheComputedHalf) {
  const Chart chart = run_checker("checker-a", "--illuminant A");
  int changed = 0;
  for (int k = 0; k < 24; ++k) {
    const glm::ivec2 c = corner(k);
    const glm::ivec3 left = code_at(chart.image, c.x + 37, c.y + 75), right = code_at(chart.image, c.x + 112, c.y + 75);
    const glm::ivec3 d = glm::abs(left - right);
    changed += std::max({d.x, d.y, d.z}) > 3;
    if (k >= 19) {  // neutral 8 .. black 2
      EXPECT_LE(std::abs(left.x - left.y), 3) << k + 1;
      EXPECT_LE(std::abs(left.y - left.z), 3) << k + 1;
    }
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(right[i], published(colorchecker_patches()[k])[i], 1);
  }
  EXPECT_GE(changed, 12) << "most coloured patches look different under A";
}

TEST(ColorCheckerCommand, BadInputIsAClearError) {
  const auto out = testing::temp_dir("checker-bad") / "checker.png";
  auto r = run_valgus("color checker -o " + out.string() + " --illuminant D99x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("valgus: unknown illuminant 'D99x'"), std::string::npos) << r.output;
  r = run_valgus("color checker -o " + out.string() + " --observer 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("valgus: unknown observer '3'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run_valgus("color checker").status, 2);  // -o is required
}

// A chart of one's own: flat reflectances 0.9 and 0.18 have L* = 116·ρ^(1/3)
// − 16 = 95.997 and 49.496 and are neutral, whatever the illuminant (the
// white adapts); their sRGB is grey.
TEST(ColorCheckerCommand, UserChart) {
  const auto dir = testing::temp_dir("checker-chart");
  testing::write_bytes(dir / "chart.csv", "nm,white,grey\n380,0.9,0.18\n780,0.9,0.18\n");
  const auto r = run_valgus("color checker --json --illuminant F11 --chart " + (dir / "chart.csv").string() +
                            " -o " + (dir / "chart.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  ASSERT_EQ(doc["patches"].size(), 2u);
  EXPECT_EQ(doc["patches"][1]["name"], "grey");
  EXPECT_NEAR(doc["patches"][0]["lab"][0].get<double>(), 95.997, 0.001);
  EXPECT_NEAR(doc["patches"][1]["lab"][0].get<double>(), 49.496, 0.001);
  EXPECT_NEAR(doc["patches"][1]["lab"][1].get<double>(), 0, 1e-9);
  EXPECT_FALSE(doc.contains("delta_e_2000_mean"));
  EXPECT_TRUE(std::filesystem::exists(dir / "chart.png"));
  testing::write_bytes(dir / "bad.csv", "nm,a\n380,x\n");
  const auto bad = run_valgus("color checker --chart " + (dir / "bad.csv").string() + " -o " +
                              (dir / "b.png").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("bad.csv:2:"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.png"));
}

}  // namespace
}  // namespace valgus
