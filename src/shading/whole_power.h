#pragma once
// x^e for a whole exponent by repeated products, as the lane kernels raise
// Phong shininess and spot exponents (incidence_lanes-inl.h, PowClamped):
// at most 2 log2(e) products where exp(e log x) takes some forty operations,
// and the scenes' exponents are whole numbers. Left to right over e's bits,
// each product rounded once: a relative error of a few ulp per bit of e,
// about what exp(e log x) has.
#include <cmath>

namespace valgus::shading {

// Exponents raised by products: whole numbers 1 ... 1024 (at most 20 products).
inline bool whole_power(float e) { return e >= 1.0f && e <= 1024.0f && e == std::floor(e); }

// The base below which x^e < 1e-30 (0 for an exponent that is not a
// whole_power). Lanes take such powers as 0 instead of multiplying down into
// denormal floats, which x86 computes through a microcode assist costing
// about a hundred cycles; 1e-30 of a light's colour is far below any output
// code.
inline float whole_power_floor(float e) {
  return whole_power(e) ? static_cast<float>(std::pow(1e-30, 1.0 / e)) : 0.0f;
}

}  // namespace valgus::shading
