// bench/speed_probe: how fast this machine's core runs right now, for the
// benchmark's notes (docs/performance.md, "Machine speed probe"). On a
// shared virtual machine the core's speed changes with the minute (another
// guest on the same core, most likely): a dependent chain of arithmetic
// hardly notices, code that keeps the load and store units busy, as valgus's
// kernels do, runs up to 1.5x slower, llvmpipe's less. Two loops of eight
// independent multiply-add chains on 16-float vectors, compiled for the
// widest vectors the CPU runs: in registers ("throughput_ms") and through
// memory, each vector loaded and stored again every step ("memory_ms", the
// one that follows valgus). Prints one JSON line of both times in ms
// (lower is faster).
#include <chrono>
#include <cstdio>

namespace {

typedef float Floats __attribute__((vector_size(64)));

template <bool kThroughMemory>
__attribute__((target_clones("avx512f", "avx2", "default"), noinline)) float chains(long iterations) {
  Floats a[8];
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 16; ++i) a[k][i] = 1.0f + float(k) + float(i) / 16.0f;
  const Floats m = (Floats){} + 0.999999f, c = (Floats){} + 1e-7f;
  for (long n = 0; n < iterations; ++n) {
    for (int k = 0; k < 8; ++k) a[k] = a[k] * m + c;
    if constexpr (kThroughMemory) asm volatile("" : : "r"(a) : "memory");
  }
  float sum = 0;
  for (int k = 0; k < 8; ++k) sum += a[k][k];
  return sum;
}

template <bool kThroughMemory>
double time_ms(long iterations, float& sum) {
  const auto start = std::chrono::steady_clock::now();
  sum += chains<kThroughMemory>(iterations);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
  float sum = 0;
  const double throughput = time_ms<false>(20'000'000, sum), memory = time_ms<true>(5'000'000, sum);
  // The sums keep the loops from being optimised away.
  std::printf("{\"throughput_ms\":%.1f,\"memory_ms\":%.1f,\"finite\":%d}\n", throughput, memory, sum > 0);
  return 0;
}
