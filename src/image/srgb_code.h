#pragma once
// Exact float -> 8-bit sRGB code by table. The code is a step function of
// the linear value with steps at t_k = decode((k - 1/2) / 255); the table
// holds, for each of the 2^16-float ranges a float's top 16 bits name (the
// largest float below 1 ends the last), the code c at the range's start and
// the step t_(c+1) after it, as one 64-bit entry. No range holds more than
// one step (checked by the tests), so one comparison finishes the lookup:
// exact where computing pow in float is not, and one load and about ten
// instructions per channel, so the renderer can encode every pixel it
// shades.
#include <bit>
#include <cstdint>

namespace valgus {

class SrgbCodeTable {
 public:
  SrgbCodeTable();

  std::uint8_t operator()(float linear) const {
    if (!(linear > 0.0f)) return 0;  // also NaN
    if (linear >= 1.0f) return 255;
    const std::uint64_t entry = ranges_[std::bit_cast<std::uint32_t>(linear) >> kShift];
    const auto code = static_cast<std::uint32_t>(entry);
    return static_cast<std::uint8_t>(code + (linear >= std::bit_cast<float>(static_cast<std::uint32_t>(entry >> 32))));
  }

  static constexpr int kShift = 16;
  // Entry of range r (SIMD encoders gather these): code in the low 32 bits,
  // the float bits of the next step in the high 32 (+inf after code 255).
  const std::uint64_t* ranges() const { return ranges_; }
  // The smallest float whose code is k, k = 1 ... 255.
  float threshold(int k) const { return threshold_[k]; }

 private:
  float threshold_[257];  // [0] = 0, [256] = +inf
  std::uint64_t ranges_[(0x3F800000u >> kShift) + 1];
};

// Built once, on first use.
const SrgbCodeTable& srgb_code_table();

}  // namespace valgus
