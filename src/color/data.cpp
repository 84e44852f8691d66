// The compiled-in colour tables, looked up by their path under data/.
#include <valgus/color/data.h>
#include <valgus/error.h>

#include "color/embedded_data.h"

#include <sstream>

namespace valgus {

std::string_view data_file(const std::string& relative) {
  for (const detail::EmbeddedFile& f : detail::embedded_files())
    if (f.path == relative) return f.text;
  throw Error("no compiled-in table data/" + relative);
}

SpectralTable load_data_table(const std::string& relative, const SpectralCsvOptions& options) {
  std::istringstream in{std::string(data_file(relative))};
  return parse_spectral_csv(in, "data/" + relative, options);
}

}  // namespace valgus
