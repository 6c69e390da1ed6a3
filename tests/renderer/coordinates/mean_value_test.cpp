// Property tests for mean value coordinates (docs/math.md §1, table §6.1).

#include "renderer/coordinates/mean_value.h"

#include <gtest/gtest.h>

#include "tests/renderer/coordinates/test_cages.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace morphox {
namespace {

using namespace coordinate_test;

std::vector<double> mvc(const Cage& cage, Vec2 x) {
  std::vector<double> out(cage.size());
  mean_value_coordinates(cage, x, out);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Properties over cage shape × orientation.

class MeanValueCage : public ::testing::TestWithParam<std::tuple<CageShape, bool>> {
 protected:
  void SetUp() override {
    const auto& [shape, reverse] = GetParam();
    cage_ = reverse ? reversed(shape.cage) : shape.cage;
    diameter_ = bbox_diameter(cage_);
  }

  std::vector<Vec2> random_points(int count, std::uint64_t seed) const {
    return coordinate_test::random_points(cage_, count, seed);
  }

  Cage cage_;
  double diameter_ = 0.0;
};

TEST_P(MeanValueCage, PartitionOfUnityAndLinearReproduction) {
  int inside_count = 0;
  double worst_sum = 0.0, worst_position = 0.0;
  for (const Vec2 x : random_points(2000, 1)) {
    const std::vector<double> lambda = mvc(cage_, x);
    ASSERT_TRUE(all_finite(lambda));
    const double sum_error = std::abs(sum(lambda) - 1.0);
    const double position_error = length(combine(cage_, lambda) - x);
    EXPECT_LE(sum_error, 1e-13) << x.x << "," << x.y;
    EXPECT_LE(position_error, 1e-12 * diameter_) << x.x << "," << x.y;
    worst_sum = std::max(worst_sum, sum_error);
    worst_position = std::max(worst_position, position_error / diameter_);
    inside_count += inside(cage_, x);
  }
  // The sample must exercise both regions.
  EXPECT_GT(inside_count, 100);
  EXPECT_LT(inside_count, 1900);
  RecordProperty("max_partition_error", scientific(worst_sum));
  RecordProperty("max_reproduction_error_over_L", scientific(worst_position));
}

TEST_P(MeanValueCage, OrientationDoesNotChangeCoordinates) {
  const Cage flipped = reversed(cage_);
  for (const Vec2 x : random_points(300, 2)) {
    EXPECT_LE(max_abs_diff(mvc(cage_, x), reversed(mvc(flipped, x))), 1e-14);
  }
}

TEST_P(MeanValueCage, SimilarityInvariance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  // Shifts and scales of the cage's own size: a unit cage moved 500 units away would lose
  // ~1e-13 of its vertex precision in the input itself.
  std::uniform_real_distribution<double> log_scale(-1.0, 1.0);
  std::uniform_real_distribution<double> shift(-2.0 * diameter_, 2.0 * diameter_);
  for (int trial = 0; trial < 5; ++trial) {
    const double theta = angle(rng);
    const double c = std::cos(theta), s = std::sin(theta);
    const double k = std::exp(log_scale(rng));
    const Vec2 t = {shift(rng), shift(rng)};
    const auto transform = [&](Vec2 p) {
      return Vec2{k * (c * p.x - s * p.y) + t.x, k * (s * p.x + c * p.y) + t.y};
    };
    Cage moved;
    for (const Vec2 v : cage_) moved.push_back(transform(v));
    for (const Vec2 x : random_points(200, 10 + trial)) {
      // The rounding of the transformed inputs (~u·|T(v)|) moves λ by that over the distance
      // to the boundary; keep away from it so the test measures the coordinates.
      if (distance_to_boundary(cage_, x) < 1e-3 * diameter_) continue;
      EXPECT_LE(max_abs_diff(mvc(cage_, x), mvc(moved, transform(x))), 1e-14);
    }
  }
}

TEST_P(MeanValueCage, AffinePrecision) {
  // MVC are not affine invariant, but a deformed cage A(P) reproduces A exactly.
  const auto affine = [](Vec2 p) {
    return Vec2{1.7 * p.x + 0.9 * p.y + 13.0, -0.4 * p.x + 0.6 * p.y - 7.0};
  };
  Cage pose;
  for (const Vec2 v : cage_) pose.push_back(affine(v));
  const double pose_diameter = bbox_diameter(pose);
  for (const Vec2 x : random_points(500, 4)) {
    const Vec2 deformed = combine(pose, mvc(cage_, x));
    EXPECT_LE(length(deformed - affine(x)), 1e-12 * pose_diameter);
  }
}

TEST_P(MeanValueCage, LagrangeAtVertices) {
  for (std::size_t i = 0; i < cage_.size(); ++i) {
    const std::vector<double> lambda = mvc(cage_, cage_[i]);
    for (std::size_t j = 0; j < cage_.size(); ++j) EXPECT_EQ(lambda[j], i == j ? 1.0 : 0.0);
  }
}

TEST_P(MeanValueCage, LinearAlongEdges) {
  const std::size_t n = cage_.size();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> param(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = cage_[i], b = cage_[(i + 1) % n];
    for (const double t_nominal : {0.5, 0.25, param(rng), param(rng), param(rng)}) {
      const Vec2 x = a + t_nominal * (b - a);
      // The rounded point is a few ulps off the segment: compare with its own projection.
      const double t = dot(x - a, b - a) / dot(b - a, b - a);
      // Its distance from the edge line, up to ~u·|x|, moves λ by that over ℓ: this input
      // rounding, not the coordinates, dominates for pixel-scale cages far from the origin.
      const double input_rounding = 4.0 * 0x1p-53 * (std::abs(x.x) + std::abs(x.y)) / length(b - a);
      const double tolerance = std::max(1e-15, input_rounding);
      const std::vector<double> lambda = mvc(cage_, x);
      for (std::size_t j = 0; j < n; ++j) {
        const double expected = j == i ? 1.0 - t : j == (i + 1) % n ? t : 0.0;
        EXPECT_NEAR(lambda[j], expected, tolerance) << "edge " << i << " t " << t;
      }
    }
  }
}

TEST_P(MeanValueCage, WeightsNormaliseToCoordinatesAndSignOfW) {
  // W > 0 inside and < 0 outside for signed area > 0; both swap for the other orientation.
  const double orientation = signed_area(cage_) > 0.0 ? 1.0 : -1.0;
  std::vector<double> weights(cage_.size());
  for (const Vec2 x : random_points(2000, 6)) {
    const double w_sum = mean_value_weights(cage_, x, weights);
    ASSERT_TRUE(std::isfinite(w_sum));
    if (inside(cage_, x)) {
      EXPECT_GT(orientation * w_sum, 0.0) << x.x << "," << x.y;
    } else {
      EXPECT_LT(orientation * w_sum, 0.0) << x.x << "," << x.y;
    }
    std::vector<double> normalised = weights;
    for (double& w : normalised) w /= w_sum;
    EXPECT_LE(max_abs_diff(normalised, mvc(cage_, x)), 1e-14);
  }
}

INSTANTIATE_TEST_SUITE_P(MeanValueShapes, MeanValueCage,
                         ::testing::Combine(::testing::ValuesIn(cage_shapes()), ::testing::Bool()),
                         [](const ::testing::TestParamInfo<MeanValueCage::ParamType>& info) {
                           return std::get<0>(info.param).name +
                                  (std::get<1>(info.param) ? "_Reversed" : "_AsGiven");
                         });

// ---------------------------------------------------------------------------------------------
// CGAL boundary tests and reference values.

TEST(MeanValueSpecialPoints, CgalQueriesNearVerticesAndEdgesOfP7) {
  // CGAL test_mv_special_points: offsets of 1e-300 vanish in double next to O(1) values, so
  // these are exact vertices and exact edge points.
  constexpr double e = 1e-300;
  const std::vector<Vec2> queries = {
      {1 + e, 2 - e},       {1 + e, 1 + e},       {1, 1.5},
      {1.25, 1.25},         {1.25, 1.75},         {1.5, 1.5},
      {1.75 - e, 1.75 - e}, {1.75 - e, 1.25 + e}, {0.75 - e, 0.75 + e},
      {0.75 - e, 2.25 - e}, {0.5 + e, 1.5}};
  for (const Vec2 x : queries) {
    const std::vector<double> lambda = mvc(kP7, x);
    ASSERT_TRUE(all_finite(lambda));
    EXPECT_LT(std::abs(sum(lambda) - 1.0), 1e-15);
    EXPECT_LT(length(combine(kP7, lambda) - x), 1e-15);
  }
}

TEST(MeanValueSpecialPoints, GenuinelyTinyDistancesFromVertexAndEdges) {
  // Points really 1e-300 away: near the vertex (0,0) of P7, and near an edge moved onto x = 0.
  for (const Vec2 x : {Vec2{1e-300, 0}, Vec2{0, 1e-300}, Vec2{1e-300, 1e-300},
                       Vec2{-1e-300, 2e-300}, Vec2{3e-300, 1e-300}}) {
    for (const Cage& cage : {kP7, reversed(kP7)}) {
      const std::vector<double> lambda = mvc(cage, x);
      ASSERT_TRUE(all_finite(lambda));
      EXPECT_LT(std::abs(sum(lambda) - 1.0), 1e-15);
      EXPECT_LT(length(combine(cage, lambda) - x), 1e-15);
    }
  }
  Cage shifted = kP7;  // edge 2 = (7/4,1/2)→(7/4,5/2) moved onto x = 0, interior at x < 0
  for (Vec2& v : shifted) v.x -= 1.75;
  for (const double dx : {-1e-300, 1e-300, -1e-200, 1e-200, -1e-20, 1e-20}) {
    const Vec2 x = {dx, 1.5};
    const std::vector<double> lambda = mvc(shifted, x);
    ASSERT_TRUE(all_finite(lambda));
    const std::vector<double> expected = {0, 0, 0.5, 0.5, 0, 0, 0};
    EXPECT_LE(max_abs_diff(lambda, expected), 1e-15) << dx;
    EXPECT_LT(length(combine(shifted, lambda) - x), 1e-15);
  }
}

TEST(MeanValueWeaklyConvex, HexagonBoundaryLimits) {
  // CGAL test_mv_weakly_convex_polygon: collinear vertices (1,½) and (0,½).
  const Cage hexagon = {{0, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0, 1}, {0, 0.5}};
  struct Case {
    Vec2 x;
    std::vector<double> expected;
  };
  const std::vector<Case> cases = {
      {{1 - 1e-300, 0.25}, {0, 0.5, 0.5, 0, 0, 0}},
      {{1 - 1e-300, 0.625}, {0, 0, 0.75, 0.25, 0, 0}},
      {{1 - 1e-300, 0.875}, {0, 0, 0.25, 0.75, 0, 0}},
      {{1e-300, 0.625}, {0, 0, 0, 0, 0.25, 0.75}},
      {{1e-300, 0.375}, {0.25, 0, 0, 0, 0, 0.75}},
  };
  for (const Case& c : cases) {
    EXPECT_LE(max_abs_diff(mvc(hexagon, c.x), c.expected), 1e-15) << c.x.x << "," << c.x.y;
    EXPECT_LE(max_abs_diff(reversed(mvc(reversed(hexagon), c.x)), c.expected), 1e-15);
  }
}

TEST(MeanValueTriangle, EqualsBarycentricOnGrid) {
  // CGAL test_mv_triangle: for n = 3, PU + linear reproduction force barycentric coordinates.
  const Cage triangle = {{0, 0}, {1, 0}, {0, 1}};
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; i + j <= 100; ++j) {
      const Vec2 x = {0.01 * i, 0.01 * j};
      const std::vector<double> expected = {1.0 - x.x - x.y, x.x, x.y};
      EXPECT_LE(max_abs_diff(mvc(triangle, x), expected), 1e-14) << x.x << "," << x.y;
    }
  }
}

TEST(MeanValueTriangle, EqualsBarycentricOutside) {
  const Cage triangle = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_LE(max_abs_diff(mvc(triangle, {1, 1}), {-1, 1, 1}), 1e-14);
  for (int i = -20; i <= 40; ++i) {
    for (int j = -20; j <= 40; ++j) {
      const Vec2 x = {0.05 * i, 0.05 * j};
      if (x.x >= 0 && x.y >= 0 && x.x + x.y <= 1) continue;
      const std::vector<double> expected = {1.0 - x.x - x.y, x.x, x.y};
      EXPECT_LE(max_abs_diff(mvc(triangle, x), expected), 1e-14) << x.x << "," << x.y;
    }
  }
}

struct Reference {
  const char* name;
  const Cage* cage;
  Vec2 x;
  std::vector<double> lambda;
};

TEST(MeanValueReference, SixtyDigitValues) {
  const std::vector<Reference> references = {
      {"square (1/4,1/4)",
       &kUnitSquare,
       {0.25, 0.25},
       {0.572949016875158, 0.177050983124842, 0.072949016875158, 0.177050983124842}},
      {"square (1/4,1/2)", &kUnitSquare, {0.25, 0.5}, {0.375, 0.125, 0.125, 0.375}},
      {"square centre", &kUnitSquare, {0.5, 0.5}, {0.25, 0.25, 0.25, 0.25}},
      {"P7 (1.25,1.25)",
       &kP7,
       {1.25, 1.25},
       {0.037040114331831, 0.245663109465851, 0.319797742347736, 0.178427706925317,
        0.069240917089055, 0.023427535405709, 0.126402874434502}},
      {"P7 (0.6,1.8) on the line of edge 6",
       &kP7,
       {0.6, 1.8},
       {0.015268294900836, 0.042635751263606, 0.038991762607736, 0.041300258251069,
        0.149882779787525, 0.177980288297307, 0.533940864891922}},
      // Seed-formula regression point (docs/math.md §1.5): on the line of edge 3 through the
      // reflex vertex, where the three-point formula is off by 0.072.
      {"P7 (0.7,1.8) seed regression",
       &kP7,
       {0.7, 1.8},
       {0.022209303518370, 0.055594714379291, 0.056167894548390, 0.063181624721548,
        0.228229384370196, 0.159988593405963, 0.414628485056240}},
      {"P7 (3,1) exterior",
       &kP7,
       {3, 1},
       {-0.099386622176730, -0.046106676761831, 1.206723837309390, 0.806172473804344,
        -0.199931496469908, -0.114410773270674, -0.553060742434591}},
  };
  for (const Reference& r : references) {
    EXPECT_LE(max_abs_diff(mvc(*r.cage, r.x), r.lambda), 1e-14) << r.name;
    EXPECT_LE(max_abs_diff(reversed(mvc(reversed(*r.cage), r.x)), r.lambda), 1e-14) << r.name;
  }
}

TEST(MeanValueWeights, BoundaryReturnsInfinityAndBoundaryCoordinates) {
  std::vector<double> out(kP7.size());
  EXPECT_EQ(mean_value_weights(kP7, kP7[4], out), std::numeric_limits<double>::infinity());
  EXPECT_EQ(out, (std::vector<double>{0, 0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(mean_value_weights(kP7, {0.75, 0.75}, out), std::numeric_limits<double>::infinity());
  EXPECT_LE(max_abs_diff(out, {0.25, 0.75, 0, 0, 0, 0, 0}), 1e-16);
}

TEST(MeanValueValidation, RejectsBadInputsInReleaseBuilds) {
  std::vector<double> out(7);
  const Cage two = {{0, 0}, {1, 0}};
  std::vector<double> out2(2);
  EXPECT_THROW(mean_value_coordinates(two, {0.5, 0.5}, out2), std::invalid_argument);
  std::vector<double> too_short(6);
  EXPECT_THROW(mean_value_coordinates(kP7, {0.5, 0.5}, too_short), std::invalid_argument);
  EXPECT_THROW(mean_value_weights(kP7, {0.5, 0.5}, too_short), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mean_value_coordinates(kP7, {nan, 0.5}, out), std::invalid_argument);
  Cage bad = kP7;
  bad[3].y = std::numeric_limits<double>::infinity();
  EXPECT_THROW(mean_value_coordinates(bad, {1.25, 1.25}, out), std::invalid_argument);
}

}  // namespace
}  // namespace morphox

namespace morphox {
namespace {

// Cages of 24 vertices and more take the vectorised blocked form, which must give the
// edge-by-edge form's bits everywhere: generic points inside and outside, points at and next to
// vertices and edges (where it hands over), and far away.
TEST(MeanValueBlockedForm, GivesTheEdgeByEdgeBitsEverywhere) {
  for (const coordinate_test::Cage& cage :
       {coordinate_test::render_cage(), coordinate_test::star(100, {500, 400}, 380, 300, 0.1),
        coordinate_test::star(12, {0, 0}, 1, 0.5, 0.0)}) {
    std::vector<Vec2> points = coordinate_test::random_points(cage, 400, 11);
    for (std::size_t i = 0; i < cage.size(); i += 7) {
      const Vec2 a = cage[i], b = cage[(i + 1) % cage.size()];
      points.push_back(a);
      points.push_back(0.5 * (a + b));
      points.push_back(a + Vec2{1e-9, -2e-9});
      points.push_back(a + Vec2{3e-160, 0.0});
      points.push_back(0.25 * a + 0.75 * b + Vec2{1e-13, 1e-13});
    }
    points.push_back({1e7, -3e6});
    std::vector<double> blocked(cage.size()), reference(cage.size());
    for (const Vec2 x : points) {
      const double w_blocked = mean_value_weights(cage, x, blocked);
      const double w_reference =
          coordinates_detail::mean_value_weights_edge_by_edge(cage, x, reference);
      ASSERT_EQ(w_blocked, w_reference) << "n = " << cage.size() << " at " << x.x << ", " << x.y;
      ASSERT_EQ(blocked, reference) << "n = " << cage.size() << " at " << x.x << ", " << x.y;
    }
  }
}

}  // namespace
}  // namespace morphox
