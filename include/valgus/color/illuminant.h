#pragma once
// CIE illuminants (relative spectral power) and Planck's law.
#include <valgus/color/spectrum.h>

#include <glm/vec2.hpp>

#include <string>

namespace valgus {

// The CIE 1 nm tables (ISO/CIE 11664-2), 300-830 nm, normalised to 100 at 560 nm.
const Spectrum& illuminant_d65();
const Spectrum& illuminant_d50();
const Spectrum& illuminant_a();
// Equal-energy illuminant E: 100 at every wavelength.
Spectrum illuminant_e();

// c2 was 1.4380e-2 m·K when D50/D55/D65/D75 were named; with today's
// 1.4388e-2 the same spectra sit at 5003, 5503, 6504, 7504 K. Multiply a
// nominal temperature by this to get the CCT the daylight formulas expect.
constexpr double kNominalCctToCct = 1.4388 / 1.4380;

// CIE 15:2004 §3.1 daylight locus: chromaticity (x_D, y_D) of CIE daylight at
// correlated colour temperature `cct_kelvin` (current c2 scale), 4000-25000 K.
glm::dvec2 daylight_chromaticity(double cct_kelvin);
// CIE daylight S0 + M1·S1 + M2·S2 (M1, M2 rounded to 3 decimals as CIE 15
// prescribes), 300-830 nm on the basis' 5 nm grid, read linearly between.
Spectrum daylight(double cct_kelvin);

// Planck's law with c2 = 1.4388e-2 m·K (the CIE 15 value, ITS-90) and
// c1 = 2hc²: spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹.
double planck_radiance(double nm, double kelvin);
// planck_radiance sampled 300-830 nm at 1 nm.
Spectrum blackbody(double kelvin);

// "D65", "D50", "A", "E" (the tables); "D55", "D75", ... (two digits: a
// nominal daylight, ×100 K × kNominalCctToCct); "D6000" (four or five digits:
// daylight at that CCT in K); "F1".."F12" (also "FL1".., the CIE 015:2018
// fluorescent lamps) and "LED-B1".."LED-B5" (its phosphor LEDs), 5 nm tables
// read linearly between samples; "blackbody:T" (Planck at T kelvin). Case is
// ignored. Throws valgus::Error listing the forms.
Spectrum illuminant_by_name(const std::string& name);
// The forms illuminant_by_name reads, for help texts.
inline constexpr const char* kIlluminantForms =
    "D65, D50, A, E, Dnn (D55), Dnnnn (D6000 K), F1-F12, LED-B1-LED-B5 or blackbody:T";

}  // namespace valgus
