#include "memory/huge_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace valgus::memory {
namespace {

#if defined(__linux__) && defined(MADV_HUGEPAGE)
#ifndef MADV_COLLAPSE
constexpr int MADV_COLLAPSE = 25;  // <linux/mman.h>; glibc 2.36's headers lack it
#endif

// madvise(advice) over the whole 2 MiB pages inside the array, if it holds
// at least two; whether it was accepted.
bool advise(const void* data, std::size_t bytes, int advice) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  if (bytes < 2 * kHuge) return false;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  return end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, advice) == 0;
}
#endif

}  // namespace

void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  advise(data, bytes, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

void use_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (advise(data, bytes, MADV_HUGEPAGE)) advise(data, bytes, MADV_COLLAPSE);
#else
  (void)data, (void)bytes;
#endif
}

}  // namespace valgus::memory
