// The words and numbers of include/morphox/report.h, as the library's messages write them.
#include "morphox/report.h"

#include <gtest/gtest.h>

#include <string>

namespace morphox {
namespace {

TEST(ApiReport, BytesAreGigabytesOrWholeMegabytesRoundedUp) {
  EXPECT_EQ(format_bytes(0), "0 MB");
  EXPECT_EQ(format_bytes(1), "1 MB");
  EXPECT_EQ(format_bytes(28'000'001), "29 MB");
  EXPECT_EQ(format_bytes(999'999'999), "1000 MB");
  EXPECT_EQ(format_bytes(1'000'000'000), "1.00 GB");
  EXPECT_EQ(format_bytes(18'960'000'000), "18.96 GB");
}

TEST(ApiReport, CacheLookupsByName) {
  EXPECT_EQ(std::string(cache_lookup_name(CacheLookup::hit)), "hit");
  EXPECT_EQ(std::string(cache_lookup_name(CacheLookup::missing)), "missing");
  EXPECT_EQ(std::string(cache_lookup_name(CacheLookup::mismatch)), "mismatch");
  EXPECT_EQ(std::string(cache_lookup_name(CacheLookup::corrupt)), "corrupt");
}

}  // namespace
}  // namespace morphox
