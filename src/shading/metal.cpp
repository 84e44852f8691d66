#include "shading/metal.h"

#include "shading/fresnel.h"

#include <valgus/color/data.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/observer.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/error.h>

#include <mutex>
#include <vector>

namespace valgus::shading {
namespace {

MetalTable compute_table(Metal metal) {
  const SpectralTable nk = load_data_table(metal_data_file(metal));
  const Spectrum n = nk.spectrum("n"), k = nk.spectrum("k");
  // The visible range of the CMFs, 1 nm, as the colour module integrates.
  const std::vector<double> wavelengths = wavelength_grid(360, 830, 1);
  MetalTable table{};
  for (int i = 0; i < MetalTable::kSamples; ++i) {
    const double cos_theta = double(i) / (MetalTable::kSamples - 1);
    std::vector<double> r;
    r.reserve(wavelengths.size());
    for (double nm : wavelengths) r.push_back(fresnel_conductor(cos_theta, n(nm), k(nm)));
    const glm::dvec3 rgb =
        reflectance_color(Spectrum(wavelengths, r), illuminant_d65(), cie1931_2deg(), GamutMapping::none).srgb_linear;
    // Gold's colour lies outside sRGB (its red comes out near 1.04, as in
    // Hoffman's published table): a reflectance cannot exceed 1 nor fall
    // below 0, so each channel is clipped to [0, 1].
    table.rgb[i] = glm::vec3(glm::clamp(rgb, glm::dvec3(0), glm::dvec3(1)));
  }
  return table;
}

}  // namespace

Metal metal_by_symbol(const std::string& symbol) {
  if (symbol == "Au") return Metal::gold;
  if (symbol == "Ag") return Metal::silver;
  if (symbol == "Cu") return Metal::copper;
  if (symbol == "Al") return Metal::aluminium;
  return Metal::none;
}

const char* metal_symbol(Metal metal) {
  switch (metal) {
    case Metal::gold: return "Au";
    case Metal::silver: return "Ag";
    case Metal::copper: return "Cu";
    case Metal::aluminium: return "Al";
    case Metal::none: break;
  }
  return "";
}

std::string metal_data_file(Metal metal) {
  switch (metal) {
    case Metal::gold: return "spectra/metals/Au_gold_JohnsonChristy1972_nk.csv";
    case Metal::silver: return "spectra/metals/Ag_silver_JohnsonChristy1972_nk.csv";
    case Metal::copper: return "spectra/metals/Cu_copper_JohnsonChristy1972_nk.csv";
    case Metal::aluminium: return "spectra/metals/Al_aluminium_Rakic1995_nk.csv";
    case Metal::none: break;
  }
  throw Error("no data file for an unnamed metal");
}

const MetalTable& metal_table(Metal metal) {
  static std::mutex mutex;
  static MetalTable tables[4];
  static bool ready[4] = {};
  const int i = static_cast<int>(metal) - 1;
  if (i < 0 || i > 3) throw Error("no table for an unnamed metal");
  std::lock_guard<std::mutex> lock(mutex);  // at frame preparation only, never per pixel
  if (!ready[i]) {
    tables[i] = compute_table(metal);
    ready[i] = true;
  }
  return tables[i];
}

}  // namespace valgus::shading
