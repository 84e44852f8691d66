// CIE illuminants: tables, the daylight model and Planck's law.
#include <valgus/color/illuminant.h>
#include <valgus/color/data.h>
#include <valgus/color/number.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/error.h>

#include <cctype>
#include <cmath>

namespace valgus {

namespace {

Spectrum load_table(const std::string& file) {
  return load_data_table("spectra/" + file).spectrum(0);
}

struct DaylightBasis {
  Spectrum s0, s1, s2;
};

const DaylightBasis& daylight_basis() {
  static const DaylightBasis basis = [] {
    SpectralCsvOptions options;
    options.allow_negative = true;  // S1 and S2 are signed
    const SpectralTable t =
        load_data_table("spectra/cie_daylight_components_S0_S1_S2_5nm.csv", options);
    return DaylightBasis{t.spectrum("S0"), t.spectrum("S1"), t.spectrum("S2")};
  }();
  return basis;
}

// CIE 015:2018 Tables 10.1 and 12.1 (5 nm, 380-780 nm), one column per lamp.
const SpectralTable& fluorescent_table() {
  static const SpectralTable t = load_data_table("spectra/cie_illuminants_FL1-FL12_5nm.csv");
  return t;
}

const SpectralTable& led_table() {
  static const SpectralTable t = load_data_table("spectra/cie_illuminants_LED-B1-B5_5nm.csv");
  return t;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

const Spectrum& illuminant_d65() {
  static const Spectrum s = load_table("cie_illuminant_D65_1nm.csv");
  return s;
}

const Spectrum& illuminant_d50() {
  static const Spectrum s = load_table("cie_illuminant_D50_1nm.csv");
  return s;
}

const Spectrum& illuminant_a() {
  static const Spectrum s = load_table("cie_illuminant_A_1nm.csv");
  return s;
}

Spectrum illuminant_e() { return Spectrum({300.0, 830.0}, {100.0, 100.0}); }

glm::dvec2 daylight_chromaticity(double t) {
  if (!(t >= 4000 && t <= 25000))
    throw Error("CIE daylight is defined for 4000-25000 K, not " + std::to_string(t) + " K");
  // CIE 15:2004 eq. 3.3 / 3.4 (two branches meeting at 7000 K), then 3.2.
  const double x = t <= 7000
      ? -4.6070e9 / (t * t * t) + 2.9678e6 / (t * t) + 0.09911e3 / t + 0.244063
      : -2.0064e9 / (t * t * t) + 1.9018e6 / (t * t) + 0.24748e3 / t + 0.237040;
  const double y = -3.000 * x * x + 2.870 * x - 0.275;
  return {x, y};
}

Spectrum daylight(double cct_kelvin) {
  const glm::dvec2 xy = daylight_chromaticity(cct_kelvin);
  const double m = 0.0241 + 0.2562 * xy.x - 0.7341 * xy.y;
  // Rounding to 3 decimals is part of the CIE recipe: it is what reproduces
  // the published D50/D65 tables (see the daylight test).
  const double m1 = std::round(1000 * (-1.3515 - 1.7703 * xy.x + 5.9114 * xy.y) / m) / 1000;
  const double m2 = std::round(1000 * (0.0300 - 31.4424 * xy.x + 30.0717 * xy.y) / m) / 1000;
  const DaylightBasis& b = daylight_basis();
  std::vector<double> v(b.s0.values().size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = b.s0.values()[i] + m1 * b.s1.values()[i] + m2 * b.s2.values()[i];
  return Spectrum(b.s0.wavelengths(), std::move(v));
}

double planck_radiance(double nm, double kelvin) {
  constexpr double h = 6.62607015e-34;  // J·s, exact (SI 2019)
  constexpr double c = 299792458.0;     // m/s, exact
  constexpr double c1 = 2 * h * c * c;  // W·m²·sr⁻¹
  constexpr double c2 = 1.4388e-2;      // m·K, CIE 15:2004
  const double lambda = nm * 1e-9;
  // expm1 keeps precision where c2/(λT) is small (very hot bodies); an
  // overflow to infinity for very cold ones gives the right limit, 0.
  const double per_metre = c1 / (std::pow(lambda, 5) * std::expm1(c2 / (lambda * kelvin)));
  return per_metre * 1e-9;
}

Spectrum blackbody(double kelvin) {
  if (!(kelvin > 0) || !std::isfinite(kelvin))
    throw Error("blackbody temperature must be a positive number of kelvin, not " +
                std::to_string(kelvin));
  std::vector<double> nm = wavelength_grid(300, 830, 1), v;
  for (double l : nm) v.push_back(planck_radiance(l, kelvin));
  return Spectrum(std::move(nm), std::move(v));
}

Spectrum illuminant_by_name(const std::string& name) {
  std::string upper;
  for (char c : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "D65") return illuminant_d65();
  if (upper == "D50") return illuminant_d50();
  if (upper == "A") return illuminant_a();
  if (upper == "E") return illuminant_e();
  if ((upper.size() == 3 || upper.size() == 5 || upper.size() == 6) && upper[0] == 'D' &&
      all_digits(upper.substr(1))) {
    const double digits = std::stod(upper.substr(1));
    return daylight(upper.size() == 3 ? digits * 100 * kNominalCctToCct : digits);
  }
  // F1-F12 (CIE 15's FL1-FL12; both spellings), LED-B1-LED-B5.
  for (const std::string& f : {std::string("FL"), std::string("F")})
    if (upper.rfind(f, 0) == 0 && upper.size() <= f.size() + 2 && all_digits(upper.substr(f.size()))) {
      const int n = std::stoi(upper.substr(f.size()));
      if (n >= 1 && n <= 12) return fluorescent_table().spectrum("FL" + std::to_string(n));
    }
  for (const std::string& column : led_table().columns)
    if (upper == column) return led_table().spectrum(column);
  const std::string prefix = "BLACKBODY:";
  double kelvin;
  if (upper.rfind(prefix, 0) == 0 && parse_number(upper.substr(prefix.size()), kelvin))
    return blackbody(kelvin);
  throw Error("unknown illuminant '" + name +
              "' (valid: D65, D50, A, E, Dnn such as D55 or D75 for a nominal daylight, "
              "Dnnnn such as D6000 for daylight at that CCT in K, F1-F12, LED-B1-LED-B5, "
              "blackbody:T with T in K)");
}

}  // namespace valgus
