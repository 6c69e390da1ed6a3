#include "core/polygon.h"

#include <gtest/gtest.h>

#include <vector>

namespace morphox {
namespace {

const std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(PolygonArea, SignFollowsOrientation) {
  // (0,0) → (10,0) → (10,10) → (0,10) looks clockwise on screen (y down): positive area.
  EXPECT_DOUBLE_EQ(signed_area(square), 100.0);
  std::vector<Vec2> reversed(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(signed_area(reversed), -100.0);
}

TEST(PolygonSimple, ConvexAndConcaveAreSimple) {
  EXPECT_TRUE(is_simple_polygon(square));
  std::vector<Vec2> l_shape{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(is_simple_polygon(l_shape));
  std::vector<Vec2> star{{256, 40},  {301, 180}, {446, 186}, {330, 272}, {374, 410},
                         {256, 326}, {138, 410}, {182, 272}, {66, 186},  {211, 180}};
  EXPECT_TRUE(is_simple_polygon(star));
}

TEST(PolygonSimple, StraightAngleVertexIsSimple) {
  std::vector<Vec2> p{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_TRUE(is_simple_polygon(p));
}

TEST(PolygonSimple, BowTieIsNotSimple) {
  std::vector<Vec2> bow{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  EXPECT_FALSE(is_simple_polygon(bow));
  auto defect = find_polygon_defect(bow);
  ASSERT_TRUE(defect);
  EXPECT_EQ(defect->kind, PolygonDefect::Kind::edges_touch);
  EXPECT_EQ(defect->indices, (std::array<int, 2>{0, 2}));
}

TEST(PolygonSimple, RepeatedVertexIsNotSimple) {
  std::vector<Vec2> p{{0, 0}, {10, 0}, {10, 10}, {10, 0}, {0, 10}};
  auto defect = find_polygon_defect(p);
  ASSERT_TRUE(defect);
  EXPECT_EQ(defect->kind, PolygonDefect::Kind::repeated_vertex);
  EXPECT_EQ(defect->indices, (std::array<int, 2>{1, 3}));
}

TEST(PolygonSimple, VertexTouchingAnotherEdgeIsNotSimple) {
  // Vertex 4 lies on edge 1 (10,0)→(10,10).
  std::vector<Vec2> p{{0, 0}, {10, 0}, {10, 10}, {5, 10}, {10, 5}, {0, 10}};
  EXPECT_FALSE(is_simple_polygon(p));
}

TEST(PolygonSimple, CollinearFoldBackOfAdjacentEdgesIsNotSimple) {
  std::vector<Vec2> p{{0, 0}, {10, 0}, {5, 0}, {5, 10}};
  auto defect = find_polygon_defect(p);
  ASSERT_TRUE(defect);
  EXPECT_EQ(defect->kind, PolygonDefect::Kind::edges_touch);
}

TEST(PolygonSimple, DegenerateInputs) {
  EXPECT_FALSE(is_simple_polygon(std::vector<Vec2>{}));
  EXPECT_FALSE(is_simple_polygon(std::vector<Vec2>{{0, 0}, {1, 1}}));
  EXPECT_EQ(find_polygon_defect(std::vector<Vec2>{{0, 0}, {1, 1}})->kind,
            PolygonDefect::Kind::too_few_vertices);
  // Three collinear points fold back on themselves: not simple, whichever check fires first.
  EXPECT_FALSE(is_simple_polygon(std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}}));
}

TEST(PolygonInside, EvenOdd) {
  EXPECT_TRUE(point_in_polygon(square, {5, 5}));
  EXPECT_FALSE(point_in_polygon(square, {15, 5}));
  EXPECT_FALSE(point_in_polygon(square, {-1, -1}));
  std::vector<Vec2> l_shape{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
  EXPECT_TRUE(point_in_polygon(l_shape, {1, 3}));
  EXPECT_FALSE(point_in_polygon(l_shape, {3, 3}));
  // A ray through a vertex height must not double count.
  EXPECT_TRUE(point_in_polygon(l_shape, {1, 2}));
}

}  // namespace
}  // namespace morphox
