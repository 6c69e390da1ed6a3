#include "core/memory_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace morphox {
namespace {

constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;

const void* at(std::uintptr_t address) {
  return reinterpret_cast<const void*>(address);
}

TEST(MemoryPolicy, HugePageRangeIsTheWholeAlignedPagesInside) {
  const std::uintptr_t base = 64 * kHuge;  // an aligned address; nothing is dereferenced
  // Aligned start: every whole page.
  HugePageRange r = huge_page_range(at(base), 3 * kHuge);
  EXPECT_EQ(r.begin, base);
  EXPECT_EQ(r.end, base + 3 * kHuge);
  // Unaligned start and end: rounded inwards.
  r = huge_page_range(at(base + 1), 3 * kHuge + 5);
  EXPECT_EQ(r.begin, base + kHuge);
  EXPECT_EQ(r.end, base + 3 * kHuge);
  // Below the 4 MB threshold, or null: empty.
  r = huge_page_range(at(base), 2 * kHuge - 1);
  EXPECT_EQ(r.begin, r.end);
  r = huge_page_range(nullptr, 1 << 30);
  EXPECT_EQ(r.begin, r.end);
  // The smallest advised range: 4 MB from an unaligned start holds one whole page.
  r = huge_page_range(at(base + 1), 2 * kHuge);
  EXPECT_EQ(r.begin, base + kHuge);
  EXPECT_EQ(r.end, base + 2 * kHuge);
}

// The VmFlags of the mapping that holds `address`, from /proc/self/smaps ("" if not found).
std::string vm_flags_at(std::uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= address && address < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(MemoryPolicy, HugePageVectorIsAdvisedAndHoldsTheRequestedValues) {
  const std::size_t count = (std::size_t(3) << 20) + 13;  // 24 MB of doubles, odd length
  const std::vector<double> v = huge_page_vector<double>(count, 0.25);
  ASSERT_EQ(v.size(), count);
  for (std::size_t i = 0; i < count; i += 4099) ASSERT_EQ(v[i], 0.25);
  EXPECT_EQ(v.back(), 0.25);
  const HugePageRange range = huge_page_range(v.data(), count * sizeof(double));
  ASSERT_LT(range.begin, range.end);
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  if (modes.find("[never]") != std::string::npos || modes.empty()) {
    GTEST_SKIP() << "transparent huge pages are off on this machine";
  }
  // madvise(MADV_HUGEPAGE) marks the advised mapping "hg".
  EXPECT_NE(vm_flags_at(range.begin).find(" hg"), std::string::npos) << vm_flags_at(range.begin);
  // Small vectors are not advised, and are still filled.
  const std::vector<int> small = huge_page_vector<int>(7, 3);
  EXPECT_EQ(small, std::vector<int>(7, 3));
}

TEST(MemoryPolicy, LargeBlocksComeFromTheHeapAfterKeepLargeAllocations) {
  keep_large_allocations_for_reuse();
  const std::size_t mapped_before = mallinfo2().hblkhd;
  {
    // Larger than glibc's default mmap threshold ceiling (32 MB).
    auto block = std::make_unique<char[]>(std::size_t(40) << 20);
    block[0] = 1;
    EXPECT_EQ(mallinfo2().hblkhd, mapped_before) << "the 40 MB block was mmapped";
  }
}

}  // namespace
}  // namespace morphox
