#pragma once
// Spectral tables in CSV: the first column is the wavelength in nm, each
// further column one spectral quantity. Commas separate fields; an optional
// header row names the columns (it is recognised by a non-numeric first
// field); blank lines and lines starting with '#' are skipped; CRLF is fine.
// Every error names the file and the line.
#include <valgus/color/spectrum.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace valgus {

struct SpectralCsvOptions {
  bool allow_negative = false;  // signed quantities (the daylight basis S1, S2)
  bool nan_as_zero = false;     // the CIE 1964 table leaves z-bar undefined (NaN) above 559 nm
};

struct SpectralTable {
  std::string source;                       // the file name, for messages
  std::vector<std::string> columns;         // value columns (header names, or "column 2", ...)
  std::vector<double> wavelengths;          // nm, strictly increasing
  std::vector<std::vector<double>> values;  // values[column][row]

  // Throws valgus::Error naming the valid columns if `column` is unknown.
  Spectrum spectrum(const std::string& column,
                    Interpolation interpolation = Interpolation::linear) const;
  Spectrum spectrum(std::size_t column, Interpolation interpolation = Interpolation::linear) const;
};

SpectralTable parse_spectral_csv(std::istream& in, const std::string& source,
                                 const SpectralCsvOptions& options = {});
SpectralTable load_spectral_csv(const std::string& path, const SpectralCsvOptions& options = {});

// One spectrum of a file, read with the interpolation CIE 167 recommends for
// its grid (recommended_interpolation). `column` picks it: a header name, or
// the CSV column number as text ("2" is the first value column, the
// wavelength being column 1); empty means the file must hold exactly one.
// Errors name the file and list its columns.
Spectrum load_spectrum_csv(const std::string& path, const std::string& column = "",
                           const SpectralCsvOptions& options = {});

}  // namespace valgus
