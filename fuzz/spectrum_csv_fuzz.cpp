// parse_spectral_csv on arbitrary text, then what `color spectrum` does with
// a table it accepts: the first column as a spectrum, its colour as a
// reflectance under D65 and as an emitter.
#include "fuzz_file.h"

#include <valgus/color/illuminant.h>
#include <valgus/color/observer.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/error.h>

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const valgus::SpectralTable table = valgus::parse_spectral_csv(in, "input.csv", {});
    const valgus::Spectrum s = table.spectrum(0, valgus::recommended_interpolation(table.wavelengths));
    const valgus::Observer& observer = valgus::observer_by_name("1931");
    valgus::reflectance_color(s, valgus::illuminant_by_name("D65"), observer, valgus::GamutMapping::desaturate);
    valgus::emitter_color(s, observer, valgus::GamutMapping::clip, valgus::kLuminousEfficacy);
  } catch (const valgus::Error&) {
  }
  return 0;
}
