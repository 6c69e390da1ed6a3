#include "renderer/coordinates/mean_value_maps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {
namespace {

// A zig-zag ring of n vertices (radii R·(1 ± 0.05), alternating) and its pose on the circle of
// radius R: every vertex moves by 0.05·R, the map bends at every vertex (the scale scenes).
struct ZigZag {
  std::vector<Vec2> cage;
  std::vector<std::vector<Vec2>> poses;
};

ZigZag zig_zag(int n, Vec2 centre, double radius) {
  ZigZag z;
  std::vector<Vec2> circle;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const Vec2 u{std::cos(a), std::sin(a)};
    z.cage.push_back(centre + radius * (i % 2 == 0 ? 1.05 : 0.95) * u);
    circle.push_back(centre + radius * u);
  }
  // A second pose: the circle, sheared (the maps are evaluated for every pose at once).
  std::vector<Vec2> sheared;
  for (Vec2 p : circle) sheared.push_back({p.x + 0.3 * (p.y - centre.y), p.y});
  z.poses = {circle, sheared};
  return z;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

TEST(MeanValueMaps, AgreesWithTheExactMapsWithinItsBoundOnALargeCage) {
  const Vec2 lo{0.0, 0.0}, hi{1920.0, 1080.0};
  const ZigZag z = zig_zag(512, {960.0, 540.0}, 430.0);
  const MeanValueMaps maps(z.cage, z.poses, lo, hi);
  ASSERT_EQ(maps.values(), 4u);
  // The bound: kRelativeError × the largest displacement.
  double largest = 0.0;
  for (const auto& pose : z.poses) {
    for (std::size_t i = 0; i < z.cage.size(); ++i) {
      largest = std::max(largest, length(pose[i] - z.cage[i]));
    }
  }
  EXPECT_DOUBLE_EQ(maps.error_bound(), MeanValueMaps::kRelativeError * largest);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 2.0);
  std::vector<double> fast(4), exact(4);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    Vec2 x;
    if (k % 2 == 0) {
      x = {ux(random), uy(random)};  // anywhere, most of it far from the cage
    } else {
      // Next to the cage, where the near edges dominate.
      const std::size_t i = std::size_t(k / 2) % z.cage.size();
      const Vec2 a = z.cage[i], b = z.cage[(i + 1) % z.cage.size()];
      x = a + unit(random) * (b - a) + Vec2{jitter(random), jitter(random)};
    }
    maps.evaluate(x, fast);
    maps.evaluate_exact(x, exact);
    worst = std::max(worst, largest_difference(fast, exact));
  }
  EXPECT_LE(worst, maps.error_bound());
  // The measured error is well inside the stated bound (header: ≤ 5e-8 × the displacement).
  EXPECT_LE(worst, 0.1 * maps.error_bound());
}

TEST(MeanValueMaps, InterpolatesThePosesAtVerticesAndAlongEdges) {
  const ZigZag z = zig_zag(128, {500.0, 500.0}, 300.0);
  const MeanValueMaps maps(z.cage, z.poses, {0.0, 0.0}, {1000.0, 1000.0});
  std::vector<double> out(maps.values());
  for (std::size_t i = 0; i < z.cage.size(); i += 7) {
    maps.evaluate(z.cage[i], out);
    EXPECT_EQ(out[0], z.poses[0][i].x);
    EXPECT_EQ(out[1], z.poses[0][i].y);
    EXPECT_EQ(out[2], z.poses[1][i].x);
    EXPECT_EQ(out[3], z.poses[1][i].y);
    // On an edge: the poses' edge, linearly (the boundary rule of mean value coordinates).
    const std::size_t j = (i + 1) % z.cage.size();
    const Vec2 m = 0.25 * z.cage[i] + 0.75 * z.cage[j];
    maps.evaluate(m, out);
    const Vec2 expected = 0.25 * z.poses[0][i] + 0.75 * z.poses[0][j];
    EXPECT_NEAR(out[0], expected.x, 1e-9);
    EXPECT_NEAR(out[1], expected.y, 1e-9);
  }
}

TEST(MeanValueMaps, SmallCagesAndPointsOutsideTheBoxAreExact) {
  const ZigZag small = zig_zag(32, {50.0, 50.0}, 30.0);
  const MeanValueMaps exact_only(small.cage, small.poses, {0.0, 0.0}, {100.0, 100.0});
  EXPECT_EQ(exact_only.error_bound(), 0.0);
  const ZigZag large = zig_zag(256, {50.0, 50.0}, 30.0);
  const MeanValueMaps maps(large.cage, large.poses, {0.0, 0.0}, {100.0, 100.0});
  std::vector<double> a(4), b(4);
  for (Vec2 x : {Vec2{17.0, 81.5}, Vec2{50.0, 50.0}, Vec2{63.25, 12.0}}) {
    exact_only.evaluate(x, a);
    exact_only.evaluate_exact(x, b);
    EXPECT_EQ(a, b);
  }
  for (Vec2 x : {Vec2{-3.0, 50.0}, Vec2{150.0, 20.0}, Vec2{40.0, 100.5}}) {
    maps.evaluate(x, a);
    maps.evaluate_exact(x, b);
    EXPECT_EQ(a, b);
  }
}

TEST(MeanValueMaps, ResultsDoNotDependOnTheOrderOfQueries) {
  const ZigZag z = zig_zag(256, {400.0, 300.0}, 200.0);
  const MeanValueMaps first(z.cage, z.poses, {0.0, 0.0}, {800.0, 600.0});
  const MeanValueMaps second(z.cage, z.poses, {0.0, 0.0}, {800.0, 600.0});
  std::vector<Vec2> points;
  for (int k = 0; k < 400; ++k) points.push_back({2.0 * k + 0.37, 1.5 * k + 0.11});
  std::vector<std::vector<double>> forward, backward(points.size());
  std::vector<double> out(first.values());
  for (Vec2 x : points) {
    first.evaluate(x, out);
    forward.push_back(out);
  }
  for (std::size_t k = points.size(); k-- > 0;) {
    second.evaluate(points[k], out);
    backward[k] = out;
  }
  EXPECT_EQ(forward, backward);
}

TEST(MeanValueMaps, RejectsBadInput) {
  const ZigZag z = zig_zag(64, {0.0, 0.0}, 10.0);
  std::vector<std::vector<Vec2>> short_pose = {std::vector<Vec2>(z.cage.begin(), z.cage.end() - 1)};
  EXPECT_THROW(MeanValueMaps(z.cage, short_pose, {-20.0, -20.0}, {20.0, 20.0}),
               std::invalid_argument);
  EXPECT_THROW(MeanValueMaps(std::vector<Vec2>{{0, 0}, {1, 0}}, {}, {0, 0}, {1, 1}),
               std::invalid_argument);
  const MeanValueMaps maps(z.cage, z.poses, {-20.0, -20.0}, {20.0, 20.0});
  std::vector<double> wrong(3);
  EXPECT_THROW(maps.evaluate({0.0, 0.0}, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace morphox
