// CSV reader for spectral tables, strict enough that a bad file is reported
// at the line where it goes wrong rather than as a strange colour later.
#include <valgus/color/number.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/error.h>

#include "io/input_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <istream>
#include <sstream>

namespace valgus {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

Spectrum SpectralTable::spectrum(const std::string& column, Interpolation interpolation) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return spectrum(i, interpolation);
  std::string valid;
  for (const auto& c : columns) valid += (valid.empty() ? "" : ", ") + c;
  throw Error(source + ": no column '" + column + "' (columns: " + valid + ")");
}

Spectrum SpectralTable::spectrum(std::size_t column, Interpolation interpolation) const {
  if (column >= values.size())
    throw Error(source + ": no value column " + std::to_string(column + 1));
  return Spectrum(wavelengths, values[column], interpolation);
}

SpectralTable parse_spectral_csv(std::istream& in, const std::string& source,
                                 const SpectralCsvOptions& options) {
  SpectralTable table;
  table.source = source;
  std::string line;
  int line_no = 0;
  std::size_t field_count = 0;  // fixed by the header or the first data row
  std::string previous_nm;      // as written, for messages
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::vector<std::string> fields = split_fields(content);
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    double first_number;
    if (field_count == 0 && !parse_number(fields[0], first_number)) {
      // The header row: it names the value columns.
      if (fields.size() < 2)
        throw Error(where + "the header must name a wavelength column and at least one value column");
      table.columns.assign(fields.begin() + 1, fields.end());
      field_count = fields.size();
      continue;
    }
    if (field_count == 0) {
      if (fields.size() < 2)
        throw Error(where + "expected a wavelength and at least one value, separated by commas");
      field_count = fields.size();
      for (std::size_t c = 1; c < field_count; ++c)
        table.columns.push_back("column " + std::to_string(c + 1));
    }
    if (fields.size() != field_count)
      throw Error(where + "expected " + std::to_string(field_count) + " comma-separated fields, found " +
                  std::to_string(fields.size()));
    if (table.values.empty()) table.values.resize(field_count - 1);

    double nm;
    if (!parse_number(fields[0], nm))
      throw Error(where + "wavelength '" + fields[0] + "' is not a number");
    if (!std::isfinite(nm) || nm <= 0)
      throw Error(where + "wavelength " + fields[0] + " is not a positive number of nm");
    if (!table.wavelengths.empty() && nm <= table.wavelengths.back())
      throw Error(where + "wavelength " + fields[0] + " nm does not follow " + previous_nm +
                  " nm; wavelengths must increase strictly");
    table.wavelengths.push_back(nm);
    previous_nm = fields[0];

    for (std::size_t c = 1; c < field_count; ++c) {
      const std::string& column = table.columns[c - 1];
      double v;
      if (!parse_number(fields[c], v))
        throw Error(where + "value '" + fields[c] + "' in column '" + column + "' is not a number");
      if (std::isnan(v) && options.nan_as_zero) v = 0;
      if (!std::isfinite(v))
        throw Error(where + "value '" + fields[c] + "' in column '" + column + "' is not finite");
      if (v < 0 && !options.allow_negative)
        throw Error(where + "negative value " + fields[c] + " in column '" + column +
                    "' (a spectral power or reflectance cannot be negative)");
      table.values[c - 1].push_back(v);
    }
  }
  if (in.bad()) throw Error(source + ": read error");
  if (table.wavelengths.size() < 2)
    throw Error(source + ": needs at least 2 data rows (wavelength, value), found " +
                std::to_string(table.wavelengths.size()));
  return table;
}

// Far more than any measured table (1 nm steps over 300-2500 nm with a few
// columns is under 1 MiB): a bigger "spectrum" is not one.
constexpr std::uint64_t kMaxCsvBytes = 64ull << 20;

SpectralTable load_spectral_csv(const std::string& path, const SpectralCsvOptions& options) {
  // A regular file of bounded size only: a FIFO would block, /dev/zero never ends.
  std::istringstream in(read_regular_file(path, kMaxCsvBytes));
  return parse_spectral_csv(in, path, options);
}

Spectrum load_spectrum_csv(const std::string& path, const std::string& column,
                           const SpectralCsvOptions& options) {
  const SpectralTable table = load_spectral_csv(path, options);
  const Interpolation interpolation = recommended_interpolation(table.wavelengths);
  std::string names;
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    names += (i ? ", " : "") + std::to_string(i + 2) + " '" + table.columns[i] + "'";
  if (column.empty()) {
    if (table.columns.size() != 1)
      throw Error(path + ": holds " + std::to_string(table.columns.size()) +
                  " spectra; choose one with --column NAME or N (" + names + ")");
    return table.spectrum(0, interpolation);
  }
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    if (table.columns[i] == column) return table.spectrum(i, interpolation);
  double n;
  if (parse_number(column, n) && n == std::floor(n) && n >= 2 && n < table.columns.size() + 2)
    return table.spectrum(static_cast<std::size_t>(n) - 2, interpolation);
  throw Error(path + ": no column '" + column + "' (columns: " + names + ")");
}

}  // namespace valgus
