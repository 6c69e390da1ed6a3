#include "renderer/mesh/split_choice.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace morphox::mesh_detail {
namespace {

using Splits = std::vector<std::pair<int, int>>;

Splits as_pairs(const std::vector<EdgeSplit>& splits) {
  Splits pairs;
  for (const EdgeSplit& s : splits) pairs.push_back({s.a, s.b});
  return pairs;
}

// Vertices 0..3 of a 10 × 4 rectangle split along its diagonal 0–2; vertex 4 far right.
const std::vector<Vec2> kPositions = {{0, 0}, {10, 0}, {10, 4}, {0, 4}, {30, 0}};
const std::vector<std::array<int, 3>> kFaces = {{0, 1, 2}, {0, 2, 3}};
// Edge i of a face joins t[(i + 1) % 3] and t[(i + 2) % 3]: for {0, 1, 2}, edge 0 is 1–2
// (length 4), edge 1 is 2–0 (√116 ≈ 10.8), edge 2 is 0–1 (10).

FaceErrors errors(double e0, double e1, double e2, double centroid) {
  return {{e0, e1, e2}, centroid};
}

TEST(SplitChoice, SplitsLongEdgesOnceInFaceOrder) {
  const SplitRule rule{9.0, 1e-3, 0.1};
  // 2–0 and 0–1 of the first face, then 2–3 of the second (its 0–2 is already listed).
  EXPECT_EQ(as_pairs(choose_splits(kPositions, kFaces, {}, rule)),
            (Splits{{2, 0}, {0, 1}, {2, 3}}));
  // The length rule alone decides when edges are long: errors are not looked at.
  const std::vector<std::optional<FaceErrors>> failing = {errors(1, 1, 1, 1), errors(1, 1, 1, 1)};
  EXPECT_EQ(as_pairs(choose_splits(kPositions, kFaces, failing, rule)),
            (Splits{{2, 0}, {0, 1}, {2, 3}}));
}

TEST(SplitChoice, NothingWithoutLongEdgesOrErrors) {
  const SplitRule rule{20.0, 1e-3, 0.1};
  EXPECT_TRUE(choose_splits(kPositions, kFaces, {}, rule).empty());
  const std::vector<std::optional<FaceErrors>> unchecked = {std::nullopt, std::nullopt};
  EXPECT_TRUE(choose_splits(kPositions, kFaces, unchecked, rule).empty());
  const std::vector<std::optional<FaceErrors>> passing = {errors(1e-3, 0, 5e-4, 1e-3),
                                                          std::nullopt};
  EXPECT_TRUE(choose_splits(kPositions, kFaces, passing, rule).empty());
}

TEST(SplitChoice, SplitsEdgesWhoseMidpointFails) {
  const SplitRule rule{20.0, 1e-3, 0.1};
  // First face: edges 0 (1–2) and 2 (0–1) fail. Second face {0, 2, 3}: edge 0 is 2–3, edge 1
  // is 3–0, edge 2 is 0–2; 0–2 fails there.
  const std::vector<std::optional<FaceErrors>> failing = {errors(2e-3, 0, 3e-3, 0),
                                                          errors(0, 0, 2e-3, 0)};
  EXPECT_EQ(as_pairs(choose_splits(kPositions, kFaces, failing, rule)),
            (Splits{{1, 2}, {0, 1}, {0, 2}}));
  // NaN errors never fail.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::optional<FaceErrors>> nans = {errors(nan, nan, nan, nan), std::nullopt};
  EXPECT_TRUE(choose_splits(kPositions, kFaces, nans, rule).empty());
}

TEST(SplitChoice, FailingCentroidOrShortEdgeSplitsTheLongestEdge) {
  // Centroid only: the longest edge (2–0) of the first face.
  SplitRule rule{20.0, 1e-3, 0.1};
  const std::vector<std::optional<FaceErrors>> centroid = {errors(0, 0, 0, 2e-3), std::nullopt};
  EXPECT_EQ(as_pairs(choose_splits(kPositions, kFaces, centroid, rule)), (Splits{{2, 0}}));
  // A failing edge too short to split (1–2, length 4 ≤ min_split 5): the longest instead.
  rule.min_split = 5.0;
  const std::vector<std::optional<FaceErrors>> short_edge = {errors(2e-3, 0, 0, 0), std::nullopt};
  EXPECT_EQ(as_pairs(choose_splits(kPositions, kFaces, short_edge, rule)), (Splits{{2, 0}}));
  // Everything at most min_split: the face fails but nothing is split.
  rule.min_split = 11.0;
  EXPECT_TRUE(choose_splits(kPositions, kFaces, centroid, rule).empty());
  EXPECT_TRUE(choose_splits(kPositions, kFaces, short_edge, rule).empty());
}

TEST(SplitChoice, LongestOfEquallyLongEdgesIsTheFirst) {
  // An isosceles triangle whose two longest edges (1–2 and 2–0) are equally long.
  const std::vector<Vec2> positions = {{0, 0}, {2, 0}, {1, 5}};
  const std::vector<std::array<int, 3>> faces = {{0, 1, 2}};
  const std::vector<std::optional<FaceErrors>> centroid = {errors(0, 0, 0, 1.0)};
  EXPECT_EQ(as_pairs(choose_splits(positions, faces, centroid, {20.0, 1e-3, 0.1})),
            (Splits{{1, 2}}));
}

}  // namespace
}  // namespace morphox::mesh_detail
