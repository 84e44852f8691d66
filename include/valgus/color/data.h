#pragma once
// The colour tables (CIE observers and illuminants, ColorChecker, metals) are
// compiled into the library from the repository's data/ folder at build time:
// nothing is read from disk at run time, so a moved or installed binary has
// all of them (docs/color.md, "Tables").
#include <valgus/color/spectral_csv.h>

#include <string>
#include <string_view>

namespace valgus {

// The text of data/<relative>; throws valgus::Error naming it if there is none.
std::string_view data_file(const std::string& relative);

// data/<relative> read as a spectral CSV; messages name "data/<relative>".
SpectralTable load_data_table(const std::string& relative, const SpectralCsvOptions& options = {});

}  // namespace valgus
