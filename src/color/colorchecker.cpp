// ColorChecker data: the reflectance table (a spectral CSV) joined with the
// reference table (a CSV with a text column, read here).
#include <valgus/color/colorchecker.h>
#include <valgus/color/data.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/error.h>

#include <map>
#include <sstream>

namespace valgus {

namespace {

// Rows of the reference CSV as column name -> text.
// `relative` is under data/; `path` names it in messages.
std::vector<std::map<std::string, std::string>> read_reference(const std::string& relative,
                                                               const std::string& path) {
  std::istringstream in{std::string(data_file(relative))};
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    return fields;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size())
      throw Error(path + ":" + std::to_string(line_no) + ": expected " + std::to_string(header.size()) + " fields");
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& key, const std::string& path) {
  const auto it = row.find(key);
  try {
    if (it != row.end()) return std::stod(it->second);
  } catch (const std::exception&) {
  }
  throw Error(path + ": patch " + row.at("patch_no") + " has no number in column '" + key + "'");
}

std::vector<ColorCheckerPatch> load() {
  const SpectralTable spectra =
      load_data_table("spectra/colorchecker/colorchecker_babelcolor_avg_reflectance_380_730_10nm.csv");
  const std::string ref_file = "spectra/colorchecker/colorchecker_babelcolor_avg_reference_values.csv";
  const std::string ref_path = "data/" + ref_file;
  const auto rows = read_reference(ref_file, ref_path);
  if (rows.size() != 24 || spectra.columns.size() != 24)
    throw Error(ref_path + ": expected 24 patches in both ColorChecker tables");
  std::vector<ColorCheckerPatch> patches;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    auto v3 = [&](const char* a, const char* b, const char* c) {
      return glm::dvec3(number(r, a, ref_path), number(r, b, ref_path), number(r, c, ref_path));
    };
    patches.push_back({static_cast<int>(i + 1), r.at("patch_name"), spectra.spectrum(i, Interpolation::sprague),
                       v3("x_D50", "y_D50", "Y_D50"), v3("L_star_D50", "a_star_D50", "b_star_D50"),
                       v3("sRGB_R_8bit", "sRGB_G_8bit", "sRGB_B_8bit")});
  }
  return patches;
}

}  // namespace

const std::vector<ColorCheckerPatch>& colorchecker_patches() {
  static const std::vector<ColorCheckerPatch> patches = load();
  return patches;
}

}  // namespace valgus
