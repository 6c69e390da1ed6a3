#include "core/memory_policy.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace morphox {
namespace {

TEST(MemoryPolicy, HugePageVectorHoldsTheRequestedValues) {
  // Below the 4 MB threshold (no advice), at it, and well above it with an odd length.
  for (std::size_t count :
       {std::size_t(0), std::size_t(7), std::size_t(1) << 19, (std::size_t(3) << 20) + 13}) {
    const std::vector<double> v = huge_page_vector<double>(count, 0.25);
    ASSERT_EQ(v.size(), count);
    for (std::size_t i = 0; i < count; i += 4099) ASSERT_EQ(v[i], 0.25);
    if (count > 0) EXPECT_EQ(v.back(), 0.25);
  }
  const std::vector<int> zeros = huge_page_vector<int>(std::size_t(5) << 20);
  EXPECT_EQ(zeros.front(), 0);
  EXPECT_EQ(zeros.back(), 0);
}

TEST(MemoryPolicy, AdviceOnAnyRangeIsHarmless) {
  std::vector<char> bytes(std::size_t(9) << 20, 'a');
  advise_huge_pages(bytes.data() + 1, bytes.size() - 1);  // unaligned start
  advise_huge_pages(nullptr, 1 << 30);
  advise_huge_pages(bytes.data(), 0);
  int local = 3;
  advise_huge_pages(&local, sizeof local);  // too small: ignored
  EXPECT_EQ(bytes[12345], 'a');
  EXPECT_EQ(local, 3);
}

}  // namespace
}  // namespace morphox
