#include "renderer/mesh/interpolation_error.h"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <optional>
#include <vector>

#include "core/parallel.h"

namespace morphox::mesh_detail {
namespace {

// Two triangles sharing the edge 0–2, plus a third sharing 2–3 with the second.
const std::vector<Vec2> kPositions = {{0, 0}, {4, 0}, {4, 2}, {0, 2}, {2, 6}};
const std::vector<std::array<int, 3>> kFaces = {{0, 1, 2}, {0, 2, 3}};

constexpr char kAll = InterpolationErrors::kEdgeMidpointsAndCentroid;
constexpr char kNone = InterpolationErrors::kNone;

// An evaluator of the coordinates (x², y, 1), counting their evaluations.
class InterpolationErrorsTest : public testing::Test {
 protected:
  std::atomic<int> calls{0};
  const CoordinateFunction coordinates = [this](Vec2 p, std::span<double> out) {
    ++calls;
    out[0] = p.x * p.x;
    out[1] = p.y;
    out[2] = 1.0;
  };
  InterpolationErrors evaluator{coordinates, 3};
};

TEST_F(InterpolationErrorsTest, MeasuresTheErrorOfLinearInterpolation) {
  const std::vector<char> checked = {kAll, kAll};
  const auto errors = evaluator.evaluate(kPositions, kFaces, checked);
  EXPECT_EQ(evaluator.evaluated(), int(kPositions.size()));
  ASSERT_EQ(errors.size(), 2u);
  ASSERT_TRUE(errors[0] && errors[1]);
  // x² interpolated linearly: (Δx)²/4 at an edge midpoint, the variance of the corners' x at
  // the centroid; y and 1 are interpolated exactly.
  const FaceErrors& e = *errors[0];  // {0, 1, 2}: edges 1–2, 2–0, 0–1
  EXPECT_NEAR(e.edge_midpoint[0], 0.0, 1e-12);
  EXPECT_NEAR(e.edge_midpoint[1], 4.0, 1e-12);
  EXPECT_NEAR(e.edge_midpoint[2], 4.0, 1e-12);
  EXPECT_NEAR(e.centroid, (0.0 + 16.0 + 16.0) / 3.0 - (8.0 / 3.0) * (8.0 / 3.0), 1e-12);
  // The shared edge has one value for both faces ({0, 2, 3}: edges 2–3, 3–0, 0–2).
  EXPECT_EQ(errors[1]->edge_midpoint[2], e.edge_midpoint[1]);
  EXPECT_NEAR(errors[1]->edge_midpoint[0], 4.0, 1e-12);
  EXPECT_NEAR(errors[1]->edge_midpoint[1], 0.0, 1e-12);
  // 5 vertices, 5 distinct edges, 2 centroids.
  EXPECT_EQ(calls, 5 + 5 + 2);
}

// An edge at the cage is measured at its quarter points too, where an error that is no
// parabola along it can peak: √x on the edge 0–1 (x from 0 to 4) leaves √x − x/2, 0.5 at the
// quarter point x = 1 (its peak) against √2 − 1 at the midpoint. Edges away from the cage keep
// the midpoint alone.
TEST(InterpolationErrors, EdgesAtTheCageAreCheckedAtTheirQuarterPoints) {
  std::atomic<int> calls{0};
  const CoordinateFunction root = [&calls](Vec2 p, std::span<double> out) {
    ++calls;
    out[0] = std::sqrt(p.x);
  };
  const std::vector<char> checked = {InterpolationErrors::kEdgeMidpoints};
  const std::vector<std::array<int, 3>> face = {{0, 1, 2}};  // edges 1–2, 2–0, 0–1
  InterpolationErrors plain(root, 1);
  const auto away = plain.evaluate(kPositions, face, checked);
  ASSERT_TRUE(away[0]);
  EXPECT_NEAR(away[0]->edge_midpoint[2], std::sqrt(2.0) - 1.0, 1e-12);
  EXPECT_EQ(calls.exchange(0), 5 + 3);
  InterpolationErrors at_cage(root, 1);
  // Vertex 0 on the cage (a cage vertex: edge 0 at t = 0), the others off it.
  const std::vector<CageLocation> locations = {{0, 0.0}, {}, {}, {}, {}};
  const auto near = at_cage.evaluate(kPositions, face, checked, locations);
  ASSERT_TRUE(near[0]);
  EXPECT_NEAR(near[0]->edge_midpoint[2], 0.5, 1e-12);  // 0–1
  EXPECT_NEAR(near[0]->edge_midpoint[1], 0.5, 1e-12);  // 2–0: the same x along it
  EXPECT_NEAR(near[0]->edge_midpoint[0], 0.0, 1e-12);  // 1–2: x = 4 throughout, exact
  EXPECT_EQ(calls.exchange(0), 5 + 3 + 2 * 2);         // two edges at vertex 0
}

TEST_F(InterpolationErrorsTest, SkipsUncheckedFacesAndReusesKnownValues) {
  const std::vector<char> first_only = {kAll, kNone};
  const auto first = evaluator.evaluate(kPositions, kFaces, first_only);
  ASSERT_TRUE(first[0]);
  EXPECT_FALSE(first[1]);
  EXPECT_EQ(calls, 5 + 3 + 1);

  // Again, with the second face: only its two new edges and its centroid are evaluated; the
  // first face's values are the cached ones, bit for bit.
  calls = 0;
  const std::vector<char> both = {kAll, kAll};
  const auto second = evaluator.evaluate(kPositions, kFaces, both);
  EXPECT_EQ(calls, 2 + 1);
  ASSERT_TRUE(second[0] && second[1]);
  EXPECT_EQ(second[0]->edge_midpoint, first[0]->edge_midpoint);
  EXPECT_EQ(second[0]->centroid, first[0]->centroid);

  // A face on vertex 4: its two new edges and its centroid (vertex 4 was evaluated with the
  // others).
  calls = 0;
  const std::vector<std::array<int, 3>> more = {{3, 2, 4}};
  const std::vector<char> one = {kAll};
  const auto third = evaluator.evaluate(kPositions, more, one);
  EXPECT_EQ(calls, 2 + 1);
  ASSERT_TRUE(third[0]);
  EXPECT_EQ(third[0]->edge_midpoint[2], second[1]->edge_midpoint[0]);  // 3–2 = 2–3
}

TEST_F(InterpolationErrorsTest, EdgeMidpointsOnlyLeaveTheCentroidUnevaluated) {
  const std::vector<char> midpoints = {InterpolationErrors::kEdgeMidpoints, kAll};
  const auto errors = evaluator.evaluate(kPositions, kFaces, midpoints);
  ASSERT_TRUE(errors[0] && errors[1]);
  EXPECT_EQ(errors[0]->centroid, 0.0);
  EXPECT_NEAR(errors[0]->edge_midpoint[1], 4.0, 1e-12);
  EXPECT_GT(errors[1]->centroid, 0.0);
  // 5 vertices, 5 distinct edges, the second face's centroid only.
  EXPECT_EQ(calls, 5 + 5 + 1);
}

TEST(InterpolationErrors, IndependentOfTheThreadCount) {
  // Enough faces for several parallel blocks.
  std::vector<Vec2> positions;
  std::vector<std::array<int, 3>> faces;
  const int side = 40;
  for (int y = 0; y <= side; ++y) {
    for (int x = 0; x <= side; ++x) positions.push_back({1.3 * x + 0.01 * y * y, 0.7 * y});
  }
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const int a = y * (side + 1) + x;
      faces.push_back({a, a + 1, a + side + 2});
      faces.push_back({a, a + side + 2, a + side + 1});
    }
  }
  const std::vector<char> checked(faces.size(), kAll);
  const CoordinateFunction f = [](Vec2 p, std::span<double> out) {
    out[0] = std::sin(p.x) * p.y;
    out[1] = 1.0 / (1.0 + p.x * p.x + p.y);
  };
  auto run = [&](int threads) {
    ThreadLimit limit(threads);
    InterpolationErrors evaluator(f, 2);
    return evaluator.evaluate(positions, faces, checked);
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_TRUE(one[k] && two[k]);
    EXPECT_EQ(one[k]->edge_midpoint, two[k]->edge_midpoint);
    EXPECT_EQ(one[k]->centroid, two[k]->centroid);
  }
}

}  // namespace
}  // namespace morphox::mesh_detail
