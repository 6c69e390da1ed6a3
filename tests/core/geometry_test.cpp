#include "core/geometry.h"

#include <gtest/gtest.h>

#include <vector>

namespace morphox {
namespace {

TEST(Geometry, BoundingBoxOfPoints) {
  const std::vector<Vec2> points = {{3, -1}, {-2, 4}, {5, 2}};
  const Box2 box = bounding_box(points);
  EXPECT_EQ(box.lo, (Vec2{-2, -1}));
  EXPECT_EQ(box.hi, (Vec2{5, 4}));
  const std::vector<Vec2> one = {{7, 8}};
  EXPECT_EQ(bounding_box(one).lo, (Vec2{7, 8}));
  EXPECT_EQ(bounding_box(one).hi, (Vec2{7, 8}));
  EXPECT_THROW(bounding_box(std::vector<Vec2>{}), std::invalid_argument);
}

TEST(Geometry, BoundingBoxGrowsAStartBox) {
  const std::vector<Vec2> points = {{-3, 2}, {4, 12}};
  const Box2 box = bounding_box(points, Box2{{0, 0}, {10, 10}});
  EXPECT_EQ(box.lo, (Vec2{-3, 0}));
  EXPECT_EQ(box.hi, (Vec2{10, 12}));
  const Box2 unchanged = bounding_box(std::vector<Vec2>{}, Box2{{1, 2}, {3, 4}});
  EXPECT_EQ(unchanged.lo, (Vec2{1, 2}));
  EXPECT_EQ(unchanged.hi, (Vec2{3, 4}));
}

TEST(Geometry, DistanceToSegment) {
  const Vec2 a{0, 0}, b{10, 0};
  EXPECT_DOUBLE_EQ(distance_to_segment({5, 3}, a, b), 3.0);    // beside the interior
  EXPECT_DOUBLE_EQ(distance_to_segment({-3, 4}, a, b), 5.0);   // past a
  EXPECT_DOUBLE_EQ(distance_to_segment({13, -4}, a, b), 5.0);  // past b
  EXPECT_DOUBLE_EQ(distance_to_segment({7, 0}, a, b), 0.0);    // on it
  EXPECT_DOUBLE_EQ(distance_to_segment({3, 4}, a, a), 5.0);    // degenerate: distance to a
}

}  // namespace
}  // namespace morphox
