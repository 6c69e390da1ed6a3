#include "renderer/render/mesh_snapping.h"

#include <gtest/gtest.h>

#include <random>

#include "renderer/render/parallel.h"

namespace morphox {
namespace {

// Many random triangles (more than one parallel block) over a canvas 300 rows tall.
std::vector<SnappedTriangle> random_snapped(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-10.0, 110.0), y(-10.0, 310.0), d(-9.0, 9.0);
  std::vector<SnappedTriangle> out;
  for (int i = 0; out.size() < std::size_t(count); ++i) {
    const Vec2 a{x(rng), y(rng)};
    SnappedTriangle t;
    if (snap_triangle(a, a + Vec2{d(rng), d(rng)}, a + Vec2{d(rng), d(rng)}, i, 100, 300, t)) {
      out.push_back(t);
    }
  }
  return out;
}

TEST(MeshSnapping, BandsListEveryTriangleOnceInEachBandItReaches) {
  const std::vector<SnappedTriangle> snapped = random_snapped(20000, 3);
  const TriangleBands bands = bin_triangles_by_band(snapped, 300, 32);
  ASSERT_EQ(bands.count(), 10u);  // ⌈300 / 32⌉
  std::vector<std::vector<std::uint32_t>> expected(10);
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    for (int b = snapped[i].row_begin / 32; b <= (snapped[i].row_end - 1) / 32; ++b) {
      expected[b].push_back(std::uint32_t(i));  // increasing within each band
    }
  }
  for (std::size_t b = 0; b < bands.count(); ++b) {
    const auto band = bands.band(b);
    EXPECT_EQ(std::vector<std::uint32_t>(band.begin(), band.end()), expected[b]) << "band " << b;
  }
}

TEST(MeshSnapping, BinningIsTheSameForAnyThreadCount) {
  const std::vector<SnappedTriangle> snapped = random_snapped(30000, 5);
  TriangleBands one, two;
  {
    ThreadLimit limit(1);
    one = bin_triangles_by_band(snapped, 300, 16);
  }
  {
    ThreadLimit limit(2);
    two = bin_triangles_by_band(snapped, 300, 16);
  }
  EXPECT_EQ(one.items, two.items);
  EXPECT_EQ(one.start, two.start);
}

TEST(MeshSnapping, AnEmptyListGivesEmptyBands) {
  const TriangleBands bands = bin_triangles_by_band({}, 70, 32);
  ASSERT_EQ(bands.count(), 3u);
  for (std::size_t b = 0; b < 3; ++b) EXPECT_TRUE(bands.band(b).empty());
}

}  // namespace
}  // namespace morphox
