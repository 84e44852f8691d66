#pragma once
// Exact float -> 8-bit sRGB code by table. The code is a step function of
// the linear value with steps at t_k = decode((k - 1/2) / 255), so the table
// holds the smallest float >= t_k for every k, and a second table indexed by
// the float's top 16 bits gives the code at the start of each of its
// 2^16-float ranges (the largest float below 1 ends the last); no range holds more than one step (checked by the
// tests), so one comparison finishes the lookup. That is exact where
// computing pow in float is not, and about ten instructions per channel, so
// the renderer can encode every pixel it shades.
#include <bit>
#include <cstdint>

namespace valgus {

class SrgbCodeTable {
 public:
  SrgbCodeTable();

  std::uint8_t operator()(float linear) const {
    if (!(linear > 0.0f)) return 0;  // also NaN
    if (linear >= 1.0f) return 255;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    const std::int32_t code = start_[bits >> kShift];
    return static_cast<std::uint8_t>(code + (linear >= threshold_[code + 1]));
  }

  // The tables, for SIMD encoders: starts()[bits >> kShift] is the code at
  // the start of the float's range, thresholds()[k] the smallest float whose
  // code is k (k = 1 ... 255), thresholds()[256] = +inf.
  static constexpr int kShift = 16;
  const std::int32_t* starts() const { return start_; }
  const float* thresholds() const { return threshold_; }

 private:
  float threshold_[257];
  std::int32_t start_[(0x3F800000u >> kShift) + 1];  // 32-bit for SIMD gathers
};

// Built once, on first use.
const SrgbCodeTable& srgb_code_table();

}  // namespace valgus
