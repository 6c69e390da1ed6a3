#include "scene/arap_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/polygon.h"
#include "tests/scene/test_shapes.h"

namespace morphox {
namespace {

using testing::star;

double triangle_area(std::span<const Vec2> p, const std::array<int, 3>& t) {
  return 0.5 * cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
}

void expect_valid_triangulation(std::span<const Vec2> polygon) {
  const auto triangles = ear_clip_triangulation(polygon);
  ASSERT_EQ(triangles.size(), polygon.size() - 2);
  const double area = signed_area(polygon);
  double sum = 0.0;
  for (const auto& t : triangles) {
    const double a = triangle_area(polygon, t);
    EXPECT_GT(a * area, 0.0) << "triangle with the wrong orientation or no area";
    sum += a;
  }
  EXPECT_NEAR(sum, area, 1e-9 * std::abs(area));
}

TEST(EarClipping, ConvexStarAndBothOrientations) {
  std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  expect_valid_triangulation(square);
  std::vector<Vec2> s = star(5, {50, 50}, 40, 15);
  expect_valid_triangulation(s);
  std::reverse(s.begin(), s.end());
  expect_valid_triangulation(s);
}

TEST(EarClipping, CollinearVerticesGiveNoZeroAreaTriangles) {
  // A rectangle whose long edges carry many collinear vertices, and an L shape.
  std::vector<Vec2> rect;
  for (int i = 0; i <= 10; ++i) rect.push_back({10.0 * i, 0});
  for (int i = 10; i >= 0; --i) rect.push_back({10.0 * i, 20});
  expect_valid_triangulation(rect);
  std::vector<Vec2> l{{0, 0}, {5, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {5, 15}, {0, 15}, {0, 5}};
  expect_valid_triangulation(l);
}

TEST(ArapInterpolation, KeyParametersGiveTheKeysBack) {
  const std::vector<Vec2> rest = star(6, {0, 0}, 100, 45);
  std::vector<Vec2> bent = rest;
  for (std::size_t i = 0; i < bent.size(); ++i) {
    bent[i] = {bent[i].x + 0.002 * bent[i].y * bent[i].y, bent[i].y + 10.0 * std::sin(0.1 * i)};
  }
  const std::vector<std::vector<Vec2>> keys{rest, bent};
  const ArapInterpolation arap(rest, keys);
  ASSERT_TRUE(arap.usable());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::vector<Vec2> back = arap.pose_from_parameters(arap.key_parameters()[k]);
    for (std::size_t i = 0; i < rest.size(); ++i) {
      EXPECT_NEAR(back[i].x, keys[k][i].x, 1e-9);
      EXPECT_NEAR(back[i].y, keys[k][i].y, 1e-9);
    }
  }
}

TEST(ArapInterpolation, AnglesAreUnwrappedAcrossKeys) {
  const std::vector<Vec2> rest = star(4, {0, 0}, 10, 5);
  std::vector<std::vector<Vec2>> keys;
  for (int k = 0; k <= 3; ++k) {
    const double a = k * 2.0 * std::numbers::pi / 3.0;  // 0°, 120°, 240°, 360°
    std::vector<Vec2> pose;
    for (const Vec2& v : rest) {
      pose.push_back(
          {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y});
    }
    keys.push_back(pose);
  }
  const ArapInterpolation arap(rest, keys);
  const std::size_t m = arap.triangles().size();
  for (std::size_t t = 0; t < m; ++t) {
    EXPECT_NEAR(arap.key_parameters()[3][4 * t], 2.0 * std::numbers::pi, 1e-9);
  }
}

}  // namespace
}  // namespace morphox
