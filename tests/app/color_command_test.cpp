// `valgus color convert|spectrum` run as a user would: outputs checked
// against hand-derived or published values, bad input against exit codes
// and messages.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace valgus {
namespace {

using testing::run_valgus;

std::string write_file(const std::string& test, const std::string& name, const std::string& text) {
  const auto path = testing::temp_dir(test) / name;
  std::ofstream(path) << text;
  return path.string();
}

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(ColorCommand, ConvertOneTripleWithTenDigits) {
  const auto r = run_valgus("color convert --from srgb --to xyz 1 1 1");
  ASSERT_EQ(r.status, 0) << r.output;
  // D65 as (0.3127, 0.3290) at Y = 100: 100·0.3127/0.3290 = 95.04559271...
  EXPECT_EQ(r.output, "95.04559271 100 108.9057751\n");
}

TEST(ColorCommand, ConvertReadsTriplesFromStdin) {
  const std::string in = write_file("color-stdin", "in.txt", "1 0 0\n\n# a comment\n0, 1, 0\n0.5\t0.5 0.5\n");
  const auto r = run_valgus("color convert --from srgb --to hsv < " + in);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "0 1 1\n120 1 1\n0 0 0.5\n");
}

TEST(ColorCommand, ConvertNegativeValuesAndJson) {
  const auto r = run_valgus("color convert --from lab --to lab --json 50 -20 -30");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  EXPECT_EQ(doc["from"], "lab");
  ASSERT_EQ(doc["results"].size(), 1u);
  const auto out = doc["results"][0]["output"];
  EXPECT_NEAR(out[0].get<double>(), 50, 1e-9);
  EXPECT_NEAR(out[1].get<double>(), -20, 1e-9);
  EXPECT_NEAR(out[2].get<double>(), -30, 1e-9);
}

TEST(ColorCommand, ConvertGamutMappingClips) {
  // Display P3 green is outside sRGB: clipped, every channel is within 0..1.
  const auto r = run_valgus("color convert --from display-p3 --to srgb --gamut clip 0 1 0");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto v = numbers(r.output);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[1], 1);
  EXPECT_GE(v[2], 0);
}

TEST(ColorCommand, UnknownSpaceListsTheValidOnes) {
  const auto r = run_valgus("color convert --from srgb --to cmyk 1 1 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("valgus: unknown colour space 'cmyk' (valid: srgb, srgb-linear"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hls)"), std::string::npos) << r.output;
}

// A colour that cannot be read is bad input (1) wherever it comes from; a
// missing --to or an --8bit that cannot apply is command-line misuse (2).
TEST(ColorCommand, ConvertBadInput) {
  const auto two = run_valgus("color convert --from srgb --to xyz 1 1");
  EXPECT_EQ(two.status, 1);
  EXPECT_NE(two.output.find("valgus: input: expected 3 numbers, found 2"), std::string::npos) << two.output;
  EXPECT_EQ(run_valgus("color convert --from srgb --to xyz 1 x 1").status, 1);
  const auto no_from = run_valgus("color convert --to xyz 1 1 1");
  EXPECT_EQ(no_from.status, 1);
  EXPECT_NE(no_from.output.find("give --from SPACE"), std::string::npos) << no_from.output;
  EXPECT_EQ(run_valgus("color convert --from srgb 1 1 1").status, 2);
  EXPECT_EQ(run_valgus("color convert --from lab --to srgb --8bit 50 0 0").status, 2);
  const std::string in = write_file("color-bad-stdin", "in.txt", "1 0 0\n0.5 0.5\n");
  const auto r = run_valgus("color convert --from srgb --to xyz < " + in);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("valgus: stdin line 2: expected 3 numbers, found 2"), std::string::npos) << r.output;
  const std::string nan = write_file("color-nan-stdin", "in.txt", "1 nan 0\n");
  EXPECT_EQ(run_valgus("color convert --from srgb --to xyz < " + nan).status, 1);
}

// The example: 255 128 64 read as 0..1 sRGB is far outside the
// space, so it warns and suggests --8bit; with --8bit, #ff8040, rgb(...) it
// is one colour. Its CIELAB (D65) by hand: linear (1, 0.21586, 0.05127),
// XYZ = M·rgb = (49.42, 37.01, 9.07), L* = 116·(0.3701)^(1/3) − 16 = 67.33.
TEST(ColorCommand, ConvertReadsWhatPeopleType) {
  const auto raw = run_valgus("color convert --from srgb --to lab 255 128 64");
  EXPECT_EQ(raw.status, 0);
  EXPECT_NE(raw.output.find("valgus: warning: input: 255 128 64 is outside srgb's range (R = 255 is above 1); "
                            "for 0-255 codes give --8bit"),
            std::string::npos)
      << raw.output;
  EXPECT_EQ(run_valgus("color convert --from srgb --to lab --strict 255 128 64").status, 1);
  for (const std::string input : {"--from srgb --8bit 255 128 64", "'#ff8040'", "--from srgb '#FF8040'",
                                  "'rgb(255, 128, 64)'", "rgb\\(255, 128, 64\\)", "--from SRGB --8bit 255 128 64"}) {
    const auto r = run_valgus("color convert --to LAB " + input);
    ASSERT_EQ(r.status, 0) << input << r.output;
    const std::vector<double> lab = numbers(r.output);
    ASSERT_EQ(lab.size(), 3u) << input << r.output;
    EXPECT_NEAR(lab[0], 67.33, 0.01) << input;
  }
  // CSS names are sRGB: rebeccapurple is #663399; several --to at once.
  const auto multi = run_valgus("color convert --to hex,srgb --to hsv rebeccapurple");
  ASSERT_EQ(multi.status, 0) << multi.output;
  EXPECT_EQ(multi.output, "hex #663399\nsrgb 0.4 0.2 0.6\nhsv 270 0.6666666667 0.6\n");
  const auto wrong = run_valgus("color convert --from lab --to srgb '#fff'");
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.output.find("'#fff' is an sRGB colour"), std::string::npos) << wrong.output;
  const auto not_code = run_valgus("color convert --from srgb --to lab --8bit 255 128.5 64");
  EXPECT_EQ(not_code.status, 1);
  // stdin: hex lines are colours, other '#' lines comments.
  const std::string in = write_file("color-hex-stdin", "in.txt", "#ff0000\n# a comment\n#0f0\nnavy\n");
  const auto lines = run_valgus("color convert --to hex < " + in);
  ASSERT_EQ(lines.status, 0) << lines.output;
  EXPECT_EQ(lines.output, "#ff0000\n#00ff00\n#000080\n");
}

// --white D50: the sRGB white is L* = 100, a* = b* = 0 after Bradford
// adaptation, whatever the white; LCh of (50, 20, −20) is (50, √800, 315).
TEST(ColorCommand, ConvertWithAWhiteAndPolarSpaces) {
  const auto white = run_valgus("color convert --from srgb --to lab --white d50 1 1 1");
  ASSERT_EQ(white.status, 0) << white.output;
  const std::vector<double> lab = numbers(white.output);
  ASSERT_EQ(lab.size(), 3u);
  EXPECT_NEAR(lab[0], 100, 1e-6);
  EXPECT_NEAR(lab[1], 0, 1e-6);
  EXPECT_NEAR(lab[2], 0, 1e-6);
  const auto lch = run_valgus("color convert --from lab --to lch 50 20 -20");
  ASSERT_EQ(lch.status, 0) << lch.output;
  EXPECT_EQ(lch.output, "50 28.28427125 315\n");
  EXPECT_EQ(run_valgus("color convert --from srgb --to lab --white F99 1 1 1").status, 1);
}

// A flat 50 % reflector: Y = 50 exactly (k normalises the white to 100),
// L* = 116·0.5^(1/3) − 16, and neutral, so a* = b* = 0.
TEST(ColorCommand, SpectrumOfAGreyReflector) {
  const std::string csv = write_file("color-grey", "grey.csv", "wavelength_nm,R\n380,0.5\n780,0.5\n");
  const auto r = run_valgus("color spectrum " + csv + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  EXPECT_NEAR(doc["xyz"][1].get<double>(), 50, 1e-9);
  EXPECT_NEAR(doc["lab"][0].get<double>(), 116 * std::cbrt(0.5) - 16, 1e-9);
  EXPECT_NEAR(doc["lab"][1].get<double>(), 0, 1e-9);
  EXPECT_NEAR(doc["lab"][2].get<double>(), 0, 1e-9);
  EXPECT_TRUE(doc["in_gamut"].get<bool>());
  // Linear 0.5 encodes to 0.7353570 (IEC 61966-2-1), code 188.
  EXPECT_NEAR(doc["srgb"][0].get<double>(), 0.7353570, 1e-6);
  EXPECT_EQ(doc["srgb_8bit"][1].get<int>(), 188);
}

// 1 W in a 1 nm-wide line at 555 nm: Y = 683 lm (ȳ(555) = 1), or 680 with --k.
TEST(ColorCommand, SpectrumOfAnEmitter) {
  const std::string csv = write_file("color-line", "line.csv", "554,0\n555,1\n556,0\n");
  const auto r = run_valgus("color spectrum " + csv + " --emissive --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NEAR(nlohmann::json::parse(r.output)["xyz"][1].get<double>(), 683, 1e-9);
  const auto k = run_valgus("color spectrum " + csv + " --emissive --k 680 --json");
  ASSERT_EQ(k.status, 0) << k.output;
  EXPECT_NEAR(nlohmann::json::parse(k.output)["xyz"][1].get<double>(), 680, 1e-9);
  // The spectral locus at 555 nm lies outside the sRGB triangle.
  EXPECT_FALSE(nlohmann::json::parse(r.output)["in_gamut"].get<bool>());
}

// ColorChecker "dark skin" (BabelColor's 10 nm reflectance): its published
// sRGB under D65 is 115.29, 81.80, 67.73 (unrounded); the text output shows
// the rounded codes.
TEST(ColorCommand, SpectrumTextOutputForDarkSkin) {
  std::ifstream in(testing::source_path("data/spectra/colorchecker/colorchecker_babelcolor_avg_reflectance_380_730_10nm.csv"));
  std::string line, csv = "nm,R\n";
  std::getline(in, line);
  while (std::getline(in, line)) csv += line.substr(0, line.find(',', line.find(',') + 1)) + "\n";
  const auto r = run_valgus("color spectrum " + write_file("color-skin", "skin.csv", csv));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sRGB 8-bit   115 82 68\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in gamut     yes\n"), std::string::npos) << r.output;
}

TEST(ColorCommand, SpectrumBadFiles) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"nm,R\n400,0.5\n410,0.5,1\n", "bad.csv:3: expected 2 comma-separated fields, found 3"},
      {"nm,R\n400,0.5\n390,0.5\n", "bad.csv:3: wavelength 390 nm does not follow 400 nm"},
      {"nm,R\n400,0.5\n410,-0.1\n", "bad.csv:3: negative value -0.1 in column 'R'"},
      {"nm,R\n400,0.5\n410,abc\n", "bad.csv:3: value 'abc' in column 'R' is not a number"},
      {"nm,R,G\n400,0.5,1\n410,0.5,1\n", "bad.csv: holds 2 spectra; choose one with --column NAME or N (2 'R', 3 'G')"},
      {"nm,R\n400,1e308\n700,1e308\n", "XYZ is not finite"},
  };
  for (const Case& c : cases) {
    const auto r = run_valgus("color spectrum " + write_file("color-bad", "bad.csv", c.text));
    EXPECT_EQ(r.status, 1) << c.text;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  }
  const auto missing = run_valgus("color spectrum /nonexistent/none.csv");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("/nonexistent/none.csv: no such file"), std::string::npos) << missing.output;
}

TEST(ColorCommand, SpectrumBadOptions) {
  const std::string csv = write_file("color-opts", "grey.csv", "380,0.5\n780,0.5\n");
  const auto illuminant = run_valgus("color spectrum " + csv + " --illuminant F13");
  EXPECT_EQ(illuminant.status, 1);
  EXPECT_NE(illuminant.output.find("unknown illuminant 'F13'"), std::string::npos) << illuminant.output;
  const auto observer = run_valgus("color spectrum " + csv + " --observer 2006");
  EXPECT_EQ(observer.status, 1);
  EXPECT_NE(observer.output.find("unknown observer '2006' (valid: 1931, 1964)"), std::string::npos);
  EXPECT_EQ(run_valgus("color spectrum " + csv + " --emissive --illuminant A").status, 2);
  EXPECT_EQ(run_valgus("color spectrum " + csv + " --k 680").status, 2);
  EXPECT_EQ(run_valgus("color spectrum " + csv + " --gamut perceptual").status, 1);
  for (const char* ok : {"D50", "A", "E", "D75", "D5500", "blackbody:3200"})
    EXPECT_EQ(run_valgus("color spectrum " + csv + " --illuminant " + ok).status, 0) << ok;
}

// The shipped multi-column ColorChecker CSV: patch 13 (blue) under D50 by
// name or by column number gives BabelColor's published L*a*b* (28.872,
// 14.808, -50.147, ASTM E308 weights) within 0.01.
TEST(ColorCommand, SpectrumPicksAColumn) {
  const std::string csv = testing::source_path(
      "data/spectra/colorchecker/colorchecker_babelcolor_avg_reflectance_380_730_10nm.csv");
  for (const std::string column : {"p13_blue", "14"}) {
    const auto r = run_valgus("color spectrum --json --illuminant D50 --column " + column + " " + csv);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto doc = nlohmann::json::parse(r.output);
    EXPECT_NEAR(doc["lab"][0].get<double>(), 28.872, 0.01);
    EXPECT_NEAR(doc["lab"][1].get<double>(), 14.808, 0.01);
    EXPECT_NEAR(doc["lab"][2].get<double>(), -50.147, 0.01);
  }
  const auto none = run_valgus("color spectrum " + csv);
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.output.find("holds 24 spectra; choose one with --column NAME or N (2 'p01_dark_skin'"),
            std::string::npos)
      << none.output;
  EXPECT_EQ(run_valgus("color spectrum --column p99 " + csv).status, 1);
}

// Percent data (a flat 50 %): read x 0.01 with a warning, so Y = 50 as for
// 0.5; --scale 0.01 does the same silently. A flat 1.2 warns that it may be
// an emitter; data wholly outside 360-830 nm cannot be seen: an error.
TEST(ColorCommand, SpectrumScaleAndSanity) {
  const std::string percent = write_file("color-percent", "p.csv", "380,50\n780,50\n");
  const auto r = run_valgus("color spectrum --json " + percent);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("values up to 50 look like percent; reading them x 0.01"), std::string::npos) << r.output;
  const auto doc = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_NEAR(doc["xyz"][1].get<double>(), 50, 1e-9);
  const auto quiet = run_valgus("color spectrum --json --scale 0.01 " + percent);
  EXPECT_EQ(quiet.output.find("warning"), std::string::npos) << quiet.output;
  EXPECT_NEAR(nlohmann::json::parse(quiet.output)["xyz"][1].get<double>(), 50, 1e-9);
  const std::string bright = write_file("color-bright", "b.csv", "380,1.2\n780,1.2\n");
  const auto b = run_valgus("color spectrum " + bright);
  EXPECT_EQ(b.status, 0);
  EXPECT_NE(b.output.find("reflectance 1.2 at 380 nm is above 1; if this is a light source, give --emissive"),
            std::string::npos)
      << b.output;
  const std::string infrared = write_file("color-ir", "ir.csv", "900,0.5\n1000,0.5\n");
  const auto ir = run_valgus("color spectrum " + infrared);
  EXPECT_EQ(ir.status, 1);
  EXPECT_NE(ir.output.find("no samples within 360-830 nm"), std::string::npos) << ir.output;
  EXPECT_EQ(run_valgus("color spectrum --scale 0 " + percent).status, 2);
}

// `color cct`: D65's chromaticity (CIE 15) is 6504 K, Duv +0.0032; white
// (#fff, sRGB's D65 (0.3127, 0.3290)) the same; far off the locus warns.
TEST(ColorCommand, CctAndDeltaE) {
  for (const std::string input : {"0.31271 0.32902", "white", "'#ffffff'", "--from xyz 95.047 100 108.883"}) {
    const auto r = run_valgus("color cct --json " + input);
    ASSERT_EQ(r.status, 0) << input << r.output;
    const auto doc = nlohmann::json::parse(r.output);
    EXPECT_NEAR(doc["cct_kelvin"].get<double>(), 6504, 2) << input;
    EXPECT_NEAR(doc["duv"].get<double>(), 0.0032, 0.0001) << input;
  }
  const auto green = run_valgus("color cct 0.2 0.5");
  EXPECT_EQ(green.status, 0);
  EXPECT_NE(green.output.find("is above 0.05"), std::string::npos) << green.output;
  EXPECT_EQ(run_valgus("color cct 0.2").status, 1);
  // Sharma pair 1 (ΔE2000 2.0425) with ΔE76 and ΔE94 by hand (delta_e_test.cpp).
  const auto e = run_valgus("color delta-e --json 50,2.6772,-79.7751 '50 0 -82.7485'");
  ASSERT_EQ(e.status, 0) << e.output;
  const auto doc = nlohmann::json::parse(e.output);
  EXPECT_NEAR(doc["delta_e_76"].get<double>(), 4.00106, 1e-5);
  EXPECT_NEAR(doc["delta_e_94"].get<double>(), 1.39504, 1e-5);
  EXPECT_NEAR(doc["delta_e_2000"].get<double>(), 2.0425, 1e-4);
  // Colour text is sRGB; the same colour twice differs by 0.
  const auto same = run_valgus("color delta-e --json red '#f00'");
  ASSERT_EQ(same.status, 0) << same.output;
  EXPECT_EQ(nlohmann::json::parse(same.output)["delta_e_2000"].get<double>(), 0);
  EXPECT_EQ(run_valgus("color delta-e 50,0,0").status, 2);
  EXPECT_EQ(run_valgus("color delta-e --kl 0 50,0,0 50,0,0").status, 2);
}

// The tables are compiled in: a copy of the binary in an empty folder, run
// from there, still has its observers and illuminants (A's white under the
// 2° observer is CIE 15's (109.850, 100, 35.585)).
TEST(ColorCommand, CopiedBinaryNeedsNoDataFolder) {
  const auto dir = testing::temp_dir("color-copied-binary");
  std::filesystem::copy_file(VALGUS_BINARY, dir / "valgus");
  std::filesystem::permissions(dir / "valgus", std::filesystem::perms::owner_all);
  const std::string csv = write_file("color-copied-data", "white.csv", "380,1\n780,1\n");
  const auto r = testing::run_shell("cd " + testing::shell_quote(dir.string()) +
                                    " && ./valgus color spectrum --json --illuminant A " + csv + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = nlohmann::json::parse(r.output);
  EXPECT_NEAR(doc["lab_white"][0].get<double>(), 109.850, 0.005);
  EXPECT_NEAR(doc["lab_white"][2].get<double>(), 35.585, 0.005);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace valgus
