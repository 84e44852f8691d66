#pragma once
// Exact float -> 8-bit sRGB code by table. The code is a step function of
// the linear value with steps at t_k = decode((k - 1/2) / 255); the table
// holds, for each of the 2^16-float ranges a float's top 16 bits name (the
// largest float below 1 ends the last), the code c at the range's start and
// where in the range the step t_(c+1) after it lies, in one 32-bit entry.
// No range holds more than one step (checked by the tests), so one
// comparison finishes the lookup: exact where computing pow in float is
// not, and one load and about ten instructions per channel, so the renderer
// can encode every pixel it shades.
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
    const std::uint32_t entry = ranges_[bits >> kShift];
    return static_cast<std::uint8_t>((entry >> kCodeShift) + ((bits & kLowMask) >= (entry & kStepMask)));
  }

  static constexpr int kShift = 16;
  // Entry of range r (SIMD encoders gather these): the code at the range's
  // start in bits 17 and up; in bits 0-16 the low 16 bits of the next step's
  // float bits when that step lies in the range, else 2^16, which no
  // float's low bits reach. A positive float at or past a step in its own
  // range is one whose low bits are at or past the step's (the top bits are
  // the same), so one 32-bit entry does what the code and the step's
  // float did: half the table, and a 32-bit gather.
  static constexpr int kCodeShift = 17;
  static constexpr std::uint32_t kLowMask = (1u << kShift) - 1, kStepMask = (1u << kCodeShift) - 1;
  const std::uint32_t* ranges() const { return ranges_; }
  // The smallest float whose code is k, k = 1 ... 255.
  float threshold(int k) const { return threshold_[k]; }

 private:
  float threshold_[257];  // [0] = 0, [256] = +inf
  std::uint32_t ranges_[(0x3F800000u >> kShift) + 1];
};

// Built once, on first use.
const SrgbCodeTable& srgb_code_table();

}  // namespace valgus
