// CSV loading: good files parse; every kind of bad line is reported with its
// file and line number.
#include <valgus/color/spectral_csv.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace valgus {
namespace {

SpectralTable parse(const std::string& text, SpectralCsvOptions options = {}) {
  std::istringstream in(text);
  return parse_spectral_csv(in, "t.csv", options);
}

// The message of the Error that parsing `text` throws ("" if none).
std::string error_of(const std::string& text, SpectralCsvOptions options = {}) {
  try {
    parse(text, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ColorSpectralCsv, ReadsHeaderColumnsAndRows) {
  const SpectralTable t = parse("wavelength_nm,R,G\n# comment\n\n400,0.5,1\r\n410,+0.25,2e-1\n");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"R", "G"}));
  ASSERT_EQ(t.wavelengths, (std::vector<double>{400, 410}));
  EXPECT_EQ(t.values[0], (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(t.values[1], (std::vector<double>{1, 0.2}));
  EXPECT_DOUBLE_EQ(t.spectrum("G")(405), 0.6);
}

TEST(ColorSpectralCsv, HeaderIsOptional) {
  const SpectralTable t = parse("400, 1\n500, 2\n");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"column 2"}));
  EXPECT_DOUBLE_EQ(t.spectrum(0)(450), 1.5);
}

TEST(ColorSpectralCsv, MalformedLineNamesTheLine) {
  const std::string m = error_of("nm,v\n400,1\n410,1,2\n");
  EXPECT_NE(m.find("t.csv:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 2"), std::string::npos) << m;
}

TEST(ColorSpectralCsv, NonNumberNamesTheLineAndColumn) {
  const std::string m = error_of("nm,v\n400,1\n410,abc\n");
  EXPECT_NE(m.find("t.csv:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("'abc'"), std::string::npos) << m;
  EXPECT_NE(m.find("'v'"), std::string::npos) << m;
  EXPECT_NE(error_of("nm,v\n400,1\n4x0,1\n").find("t.csv:3: wavelength '4x0'"), std::string::npos);
}

TEST(ColorSpectralCsv, NonMonotonicWavelengthsNameTheLine) {
  const std::string m = error_of("400,1\n410,1\n405,1\n");
  EXPECT_NE(m.find("t.csv:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("increase strictly"), std::string::npos) << m;
  EXPECT_NE(error_of("400,1\n400,1\n").find("t.csv:2:"), std::string::npos);
}

TEST(ColorSpectralCsv, NegativeValuesAreRejectedUnlessAllowed) {
  const std::string m = error_of("400,1\n410,-0.5\n");
  EXPECT_NE(m.find("t.csv:2: negative value -0.5"), std::string::npos) << m;
  SpectralCsvOptions signed_values;
  signed_values.allow_negative = true;
  EXPECT_DOUBLE_EQ(parse("400,1\n410,-0.5\n", signed_values).values[0][1], -0.5);
}

TEST(ColorSpectralCsv, NanIsAnErrorUnlessItMeansZero) {
  EXPECT_NE(error_of("400,1\n410,NaN\n").find("t.csv:2:"), std::string::npos);
  EXPECT_NE(error_of("400,1\n410,inf\n").find("not finite"), std::string::npos);
  SpectralCsvOptions zero;
  zero.nan_as_zero = true;
  EXPECT_EQ(parse("400,1\n410,NaN\n", zero).values[0][1], 0.0);
}

TEST(ColorSpectralCsv, TooFewRowsOrBadWavelengths) {
  EXPECT_NE(error_of("nm,v\n400,1\n").find("at least 2 data rows"), std::string::npos);
  EXPECT_NE(error_of("").find("at least 2 data rows"), std::string::npos);
  EXPECT_NE(error_of("0,1\n10,1\n").find("t.csv:1:"), std::string::npos);
  EXPECT_NE(error_of("400\n410\n").find("t.csv:1:"), std::string::npos);
}

TEST(ColorSpectralCsv, MissingFileAndWrongColumnCount) {
  try {
    load_spectral_csv("/nonexistent/x.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.csv: no such file"), std::string::npos);
  }
  // The observer table has three value columns, not one.
  const auto three = std::filesystem::temp_directory_path() / "valgus-three-columns.csv";
  std::ofstream(three) << "nm,x,y,z\n400,1,2,3\n410,1,2,3\n";
  EXPECT_THROW(load_spectrum_csv(three.string()), Error);
  // A column picks one: by name, or by CSV column number (wavelength is 1).
  EXPECT_EQ(load_spectrum_csv(three.string(), "y").values(), std::vector<double>({2, 2}));
  EXPECT_EQ(load_spectrum_csv(three.string(), "4").values(), std::vector<double>({3, 3}));
  for (const char* bad : {"w", "1", "5", "2.5"}) EXPECT_THROW(load_spectrum_csv(three.string(), bad), Error) << bad;
  std::filesystem::remove(three);
  EXPECT_THROW(parse("nm,v\n400,1\n410,2\n").spectrum("w"), Error);
}

}  // namespace
}  // namespace valgus
