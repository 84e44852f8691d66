// Observers are read once from the CIE CSVs and kept for the program's life.
#include <valgus/color/observer.h>
#include <valgus/color/data.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/error.h>

namespace valgus {

namespace {

Observer load_observer(const std::string& name, const std::string& file) {
  SpectralCsvOptions options;
  options.nan_as_zero = true;
  const SpectralTable t = load_data_table("spectra/" + file, options);
  if (t.columns.size() != 3) throw Error(t.source + ": expected columns x_bar, y_bar, z_bar");
  return Observer{name, t.spectrum(0), t.spectrum(1), t.spectrum(2)};
}

}  // namespace

const Observer& cie1931_2deg() {
  static const Observer o = load_observer("CIE 1931 2°", "cie1931_2deg_xyz_1nm.csv");
  return o;
}

const Observer& cie1964_10deg() {
  static const Observer o = load_observer("CIE 1964 10°", "cie1964_10deg_xyz_1nm.csv");
  return o;
}

const Observer& observer_by_name(const std::string& name) {
  if (name == "1931" || name == "2") return cie1931_2deg();
  if (name == "1964" || name == "10") return cie1964_10deg();
  throw Error("unknown observer '" + name + "' (valid: 1931, 1964)");
}

}  // namespace valgus
