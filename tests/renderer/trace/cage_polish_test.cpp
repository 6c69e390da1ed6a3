#include "renderer/trace/cage_polish.h"

#include <gtest/gtest.h>

#include "core/polygon.h"
#include "renderer/trace/run_grid.h"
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

// The simplification removes the corners CGAL's Polyline_simplification_2 removes, in the same
// order, so that every traced cage is the one CGAL's simplification gives: outlines of blobs,
// of two shapes, of thin slanted lines and of speckle at distances from 0.05 to 20 px.
TEST(CagePolish, SimplificationMatchesCgal) {
  std::vector<Image> images{testing::alpha_image(96, 80, testing::blob(46, 40, 24)),
                            testing::alpha_image(60, 40,
                                                 [](double x, double y) {
                                                   return std::max(testing::blob(15, 20, 9)(x, y),
                                                                   testing::blob(44, 18, 10)(x, y));
                                                 }),
                            testing::alpha_image(48, 40, [](double x, double y) {
                              return std::abs(y - 20 - (x - 24) * 0.7) < 0.8 ? 1.0 : 0.0;
                            })};
  std::uint32_t seed = 5;
  images.push_back(testing::alpha_image(40, 36, [&](double x, double y) {
    seed = seed * 1664525u + 1013904223u;
    return std::hypot(x - 20, y - 18) < 14 && (seed >> 28) < 5 ? 1.0 : 0.0;
  }));
  int compared = 0;
  for (std::size_t k = 0; k < images.size(); ++k) {
    const Frame frame = make_frame(visible_pixels(images[k], 0.5 / 255), 14);
    for (const double margin : {0.0, 2.0}) {
      for (const double distance : {0.05, 0.3, 0.55, 1.05, 2.2, 5.0, 20.0}) {
        SCOPED_TRACE(::testing::Message()
                     << "image " << k << " margin " << margin << " distance " << distance);
        const std::optional<Regions> regions = grow(frame, margin, distance + 0.4, 1, true);
        ASSERT_TRUE(regions);
        const auto corners = trace_boundary(regions->outline);
        EXPECT_EQ(simplify(corners, distance), simplify_with_cgal(corners, distance));
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 56);
}

TEST(CagePolish, StartsAtTheTopLeftVertex) {
  std::vector<Vec2> cage{{4, 4}, {0, 4}, {0, 0}, {4, 0}};
  start_at_top_left(cage);
  EXPECT_EQ(cage, (std::vector<Vec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
}

}  // namespace
}  // namespace morphox::trace
