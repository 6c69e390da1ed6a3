// The exact map of each method: reproduces affine poses (similarities for green), undefined
// where the renderer draws nothing, and the raw Green values `coords` prints.

#include "renderer/inspect/exact_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/render/render_settings.h"
#include "scene/timeline.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

// A rectangle whose right edge (edge 1, (40, 8) → (40, 32)) may be open.
Scene rectangle_scene(CoordinateMethod method, std::vector<int> open_edges = {}) {
  Scene scene = testing::make_scene({{8, 8}, {40, 8}, {40, 32}, {8, 32}}, Exterior::clear);
  scene.coordinates.method = method;
  scene.coordinates.green.open_edges = std::move(open_edges);
  return scene;
}

// Rotation by 0.3 rad, scale 1.1 and a shift.
Vec2 similarity(Vec2 p) {
  const double c = 1.1 * std::cos(0.3), s = 1.1 * std::sin(0.3);
  return {c * p.x - s * p.y + 7.0, s * p.x + c * p.y - 5.0};
}

Pose similarity_pose(const Scene& scene) {
  Pose pose;
  for (const Vec2 v : scene.cage) pose.push_back(similarity(v));
  return pose;
}

TEST(ExactMap, MeanValueReproducesSimilaritiesEverywhere) {
  const Scene scene = rectangle_scene(CoordinateMethod::mean_value);
  const ExactMap map(coordinate_spec_for(scene));
  const Pose pose = similarity_pose(scene);
  std::vector<double> scratch;
  for (const Vec2 x : {Vec2{20, 15}, Vec2{39, 31}, Vec2{60, 20}, Vec2{-5, -7}}) {
    const std::optional<Vec2> y = map(x, pose, scratch);
    ASSERT_TRUE(y) << x.x;
    EXPECT_LT(length(*y - similarity(x)), 1e-9) << x.x;
  }
  EXPECT_THROW(map.jacobian({20, 15}, pose), std::invalid_argument);
  EXPECT_THROW(map({20, 15}, Pose(3), scratch), std::invalid_argument);
}

TEST(ExactMap, HarmonicIsUndefinedOutsideTheCage) {
  const Scene scene = rectangle_scene(CoordinateMethod::harmonic);
  const ExactMap map(coordinate_spec_for(scene));
  const Pose pose = similarity_pose(scene);
  std::vector<double> scratch;
  const std::optional<Vec2> inside = map({20, 15}, pose, scratch);
  ASSERT_TRUE(inside);
  EXPECT_LT(length(*inside - similarity({20, 15})), 1e-6);
  EXPECT_FALSE(map({60, 20}, pose, scratch));
}

TEST(ExactMap, GreenFollowsTheBranchOfThePoint) {
  const Scene scene = rectangle_scene(CoordinateMethod::green, {1});
  const ExactMap map(coordinate_spec_for(scene));
  const Pose pose = similarity_pose(scene);
  std::vector<double> scratch;
  // Inside and beyond the open edge: the similarity itself.
  for (const Vec2 x : {Vec2{20, 15}, Vec2{44, 20}}) {
    const std::optional<Vec2> y = map(x, pose, scratch);
    ASSERT_TRUE(y) << x.x;
    EXPECT_LT(length(*y - similarity(x)), 1e-9) << x.x;
    EXPECT_EQ(*y, green_map(scene.cage, pose,
                            green_branch(scene.cage, scene.coordinates.green.open_edges, x), x));
  }
  // Beyond no open edge: undefined, unless a branch is given.
  EXPECT_FALSE(map({4, 20}, pose, scratch));
  const std::optional<Vec2> forced = map({4, 20}, pose, scratch, kGreenInterior);
  ASSERT_TRUE(forced);
  EXPECT_EQ(*forced, green_map(scene.cage, pose, kGreenInterior, {4, 20}));
  // The Jacobian of a similarity is its linear part, inside and beyond the open edge; where
  // the map is undefined it is the raw Green map's.
  EXPECT_EQ(map.jacobian({4, 20}, pose), green_jacobian(scene.cage, pose, kGreenInterior, {4, 20}));
  const double c = 1.1 * std::cos(0.3), s = 1.1 * std::sin(0.3);
  for (const Vec2 x : {Vec2{20, 15}, Vec2{44, 20}}) {
    const Jacobian2 j = map.jacobian(x, pose);
    EXPECT_NEAR(j[0], c, 1e-9);
    EXPECT_NEAR(j[1], -s, 1e-9);
    EXPECT_NEAR(j[2], s, 1e-9);
    EXPECT_NEAR(j[3], c, 1e-9);
  }
}

TEST(ExactMap, RawGreenValuesWhereTheMapIsUndefined) {
  const Scene scene = rectangle_scene(CoordinateMethod::green, {1});
  const CoordinateSampler sampler(coordinate_spec_for(scene));
  EXPECT_EQ(sampler.branch({44, 20}), 1);
  EXPECT_EQ(sampler.branch({20, 15}), kGreenInterior);
  EXPECT_EQ(sampler.branch({4, 20}), kGreenNotDrawn);
  std::vector<double> raw(8, 5.0), phi(4), psi(4);
  EXPECT_FALSE(sampler.evaluate_or_raw({4, 20}, raw));
  green_branch_coordinates(scene.cage, {4, 20}, CageLocation{}, kGreenInterior, phi, psi);
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(raw[i], phi[i]);
    EXPECT_EQ(raw[4 + i], psi[i]);
    sum += raw[i];
  }
  EXPECT_NEAR(sum, 0.0, 1e-12);  // outside the cage the raw φ sum to 0
  // Where the map is defined, the same values as evaluate.
  std::vector<double> a(8), b(8);
  EXPECT_TRUE(sampler.evaluate_or_raw({44, 20}, a));
  EXPECT_TRUE(sampler.evaluate({44, 20}, b));
  EXPECT_EQ(a, b);
  // Other methods: the branch is the interior.
  EXPECT_EQ(CoordinateSampler(coordinate_spec_for(rectangle_scene(CoordinateMethod::mean_value)))
                .branch({60, 20}),
            kGreenInterior);
}

}  // namespace
}  // namespace morphox
