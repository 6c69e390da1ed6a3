#include "renderer/trace/cage_polish.h"

#include <gtest/gtest.h>

#include "core/polygon.h"
#include "tests/renderer/trace/trace_support.h"

namespace morphox::trace {
namespace {

// A 24 × 24 image whose pixels [10, 14) × [10, 14) are visible.
Image square_image() {
  return testing::alpha_image(
      24, 24, [](double x, double y) { return x > 10 && x < 14 && y > 10 && y < 14 ? 1.0 : 0.0; });
}

TEST(CageBounds, ClearanceReachAndEnclosure) {
  const CageBounds bounds(visible_pixels(square_image(), 0.5 / 255), {}, 1.0, 3.0);
  EXPECT_TRUE(bounds.clear({8, 9}, {16, 9}));       // 1 px above the square
  EXPECT_FALSE(bounds.clear({8, 9.5}, {16, 9.5}));  // 0.5 px
  EXPECT_FALSE(bounds.clear({12, 8}, {12, 16}));    // through it
  EXPECT_TRUE(bounds.close({8, 8}, {16, 8}));       // the ends are 2√2 px from its corners
  EXPECT_FALSE(bounds.close({5, 8}, {16, 8}));      // (5, 8) is 5.4 px away
  const std::vector<Vec2> around{{8, 8}, {16, 8}, {16, 16}, {8, 16}};
  const std::vector<Vec2> beside{{16, 8}, {20, 8}, {20, 16}, {16, 16}};
  EXPECT_FALSE(bounds.encloses_no_pixel(around));
  EXPECT_TRUE(bounds.encloses_no_pixel(beside));
  // With a margin of 0 a segment must still not touch a visible pixel.
  const CageBounds touching(visible_pixels(square_image(), 0.5 / 255), {}, 0.0, 3.0);
  EXPECT_FALSE(touching.clear({8, 10}, {16, 10}));
  EXPECT_TRUE(touching.clear({8, 9.75}, {16, 9.75}));
  // A bridge's centre line is kept clear like a visible pixel.
  const CageBounds bridged(visible_pixels(square_image(), 0.5 / 255), {{{{2, 2}, {2, 6}}}}, 1.0,
                           3.0);
  EXPECT_FALSE(bridged.clear({1.5, 0}, {1.5, 8}));
  EXPECT_TRUE(bridged.close({1.5, 0}, {1.5, 8}));
  // Closeness is not promised along bridges: 1 px more room there (3.5 px, not 4.5 px).
  EXPECT_TRUE(bridged.close({5.5, 2}, {5.5, 6}));
  EXPECT_FALSE(bridged.close({6.5, 2}, {6.5, 6}));
  EXPECT_FALSE(bounds.close({5.5, 2}, {5.5, 6}));
}

TEST(CagePolish, ShortEdgesAreMergedWithinTheBounds) {
  const Image image = square_image();
  const double margin = 1.0, reach = margin + 1.5;
  const CageBounds bounds(visible_pixels(image, 0.5 / 255), {}, margin, reach);
  // 1.5 px around the square, with its corners cut by edges of 0.35 and 0.25 px.
  std::vector<Vec2> cage{{8.75, 8.5},   {15.5, 8.5}, {15.5, 15.25},
                         {15.25, 15.5}, {8.5, 15.5}, {8.5, 8.75}};
  merge_short_edges(cage, bounds, 1.0, 0.25);
  ASSERT_TRUE(is_simple_polygon(cage));
  for (std::size_t i = 0; i < cage.size(); ++i) {
    EXPECT_GE(length(cage[(i + 1) % cage.size()] - cage[i]), 1.0) << i;
  }
  testing::expect_cage_bounds(cage, image, 0.5 / 255, margin, reach);
  EXPECT_LT(cage.size(), 6u);
}

TEST(CagePolish, NothingIsMergedBeyondTheBounds) {
  const Image image = square_image();
  // The reach is 0.1 px beyond the margin: no new edge can be certified close enough...
  const CageBounds tight(visible_pixels(image, 0.5 / 255), {}, 1.0, 1.1);
  const std::vector<Vec2> cage{{8.75, 8.5},   {15.5, 8.5}, {15.5, 15.25},
                               {15.25, 15.5}, {8.5, 15.5}, {8.5, 8.75}};
  std::vector<Vec2> merged = cage;
  merge_short_edges(merged, tight, 1.0, 0.25);
  EXPECT_EQ(merged, cage);
  // ...and with a margin of 1.5 px the cut corners cannot go (nor can they move in).
  const CageBounds wide(visible_pixels(image, 0.5 / 255), {}, 1.5, 10.0);
  merged = cage;
  merge_short_edges(merged, wide, 1.0, 0.25);
  testing::expect_cage_bounds(merged, image, 0.5 / 255, 1.5 - 1e-9, 10.0);
}

TEST(CagePolish, StartsAtTheTopLeftVertex) {
  std::vector<Vec2> cage{{4, 4}, {0, 4}, {0, 0}, {4, 0}};
  start_at_top_left(cage);
  EXPECT_EQ(cage, (std::vector<Vec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
}

}  // namespace
}  // namespace morphox::trace
