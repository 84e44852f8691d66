#include "shading/simd_level.h"

#include <algorithm>
#include <cpuid.h>
#include <cstdlib>
#include <string_view>

namespace valgus::shading {
namespace {

// The features the kernels are compiled for, which are what Highway requires
// of its AVX2 and AVX3 targets.
// F16C, PCLMUL and AES are read from CPUID leaf 1 (ECX) directly: clang 14's
// __builtin_cpu_supports does not know "f16c" (the sanitizer build uses clang).
bool has_avx2() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d)) return false;
  const bool leaf1 = (c & bit_F16C) && (c & bit_PCLMUL) && (c & bit_AES);
  return leaf1 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("fma");
}

bool has_avx512() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
}

SimdLevel detect() {
  __builtin_cpu_init();
  if (has_avx2() && has_avx512()) return SimdLevel::avx512;
  if (has_avx2()) return SimdLevel::avx2;
  return SimdLevel::baseline;
}

// VALGUS_SIMD=baseline|avx2|avx512 caps the level (never above what the
// CPU runs), so that every kernel copy can be tested on one machine.
SimdLevel capped(SimdLevel detected) {
  const char* cap = std::getenv("VALGUS_SIMD");
  if (!cap) return detected;
  const std::string_view name(cap);
  const SimdLevel wanted = name == "baseline" ? SimdLevel::baseline
                           : name == "avx2"   ? SimdLevel::avx2
                                              : SimdLevel::avx512;
  return std::min(wanted, detected);
}

}  // namespace

SimdLevel simd_level() {
  static const SimdLevel level = capped(detect());
  return level;
}

}  // namespace valgus::shading
