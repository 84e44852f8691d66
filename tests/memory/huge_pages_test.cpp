// Huge pages are a hint: the arrays keep their contents and sizes whatever
// the system grants. Where Linux allows transparent huge pages (`madvise` or
// `always`), the process's AnonHugePages also grows by the whole 2 MiB pages
// asked for.
#include "memory/huge_pages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <numeric>
#include <string>

namespace valgus {
namespace {

// AnonHugePages of this process in KiB; -1 where /proc does not say.
long anon_huge_kib() {
  std::ifstream rollup("/proc/self/smaps_rollup");
  std::string key;
  long kib = 0;
  while (rollup >> key) {
    if (key == "AnonHugePages:") return (rollup >> kib) ? kib : -1;
    rollup.ignore(1 << 12, '\n');
  }
  return -1;
}

// Whether the kernel grants them to this process: THP not `never`, and no
// sanitizer's allocator in between (its shadow mappings count too).
bool thp_allowed() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#endif
#endif
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  return std::getline(f, line) && line.find("[never]") == std::string::npos;
}

TEST(HugePages, CollapsingAWrittenArrayKeepsEveryValue) {
  std::vector<std::uint32_t> v(3 << 20);  // 12 MiB: at least five whole 2 MiB pages
  std::iota(v.begin(), v.end(), 7u);
  const long before = anon_huge_kib();
  memory::use_huge_pages(v);
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(v[i], static_cast<std::uint32_t>(i + 7)) << i;
  if (!thp_allowed() || before < 0) GTEST_SKIP() << "no transparent huge pages here";
  // Five whole pages lie inside any 12 MiB range; collapsing may be refused
  // when the machine has no free 2 MiB block, which a test machine has.
  EXPECT_GE(anon_huge_kib() - before, 5 * 2048);
}

TEST(HugePages, GrowingDropsOldContentsAndValueInitialises) {
  std::vector<float> v(10, 3.0f);
  memory::resize_on_huge_pages(v, 5);  // fits: an ordinary resize
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[4], 3.0f);
  const long before = anon_huge_kib();
  memory::resize_on_huge_pages(v, std::size_t{5} << 20);  // 20 MiB: new storage, value-initialised
  ASSERT_EQ(v.size(), std::size_t{5} << 20);
  for (std::size_t i = 0; i < v.size(); i += 4096) ASSERT_EQ(v[i], 0.0f) << i;
  EXPECT_EQ(v.back(), 0.0f);
  if (!thp_allowed() || before < 0) GTEST_SKIP() << "no transparent huge pages here";
  EXPECT_GE(anon_huge_kib() - before, 9 * 2048);  // faulted in as at least nine whole huge pages
}

TEST(HugePages, SmallArraysAndNullAreLeftAlone) {
  memory::use_huge_pages(nullptr, 0);
  std::vector<std::uint8_t> small(1 << 20, 9);
  memory::use_huge_pages(small);
  EXPECT_EQ(small[12345], 9);
}

}  // namespace
}  // namespace valgus
