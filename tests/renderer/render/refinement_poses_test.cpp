// Which poses the mesh is refined for: keys for linear timelines, samples inside segments
// that can leave the keys' hull (splines, overshooting easing).

#include "renderer/render/refinement_poses.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/test_support.h"

namespace morphox {
namespace {

Key key_with(int frame, std::vector<Vec2> vertices) {
  Key key;
  key.frame = frame;
  key.pose.base = vertices.empty() ? PoseSpec::Base::rest : PoseSpec::Base::vertices;
  key.pose.vertices = std::move(vertices);
  return key;
}

Scene scene_with(Interpolation interpolation) {
  Scene scene = testing::make_scene({{10, 10}, {60, 10}, {60, 50}, {10, 50}});
  scene.timeline.interpolation = interpolation;
  scene.timeline.keys = {key_with(1, {}), key_with(10, {{12, 8}, {70, 14}, {58, 56}, {10, 50}}),
                         key_with(20, {{10, 10}, {50, 20}, {66, 44}, {4, 52}})};
  return scene;
}

TEST(RefinementPoses, LinearTimelinesNeedOnlyTheKeysOtherThanRest) {
  const Scene scene = scene_with(Interpolation::linear);
  const std::vector<Pose> poses = refinement_poses(scene, TimelineEvaluator(scene));
  ASSERT_EQ(poses.size(), 2u);  // the rest key is dropped
  EXPECT_EQ(poses[0], scene.timeline.keys[1].pose.vertices);
  EXPECT_EQ(poses[1], scene.timeline.keys[2].pose.vertices);
}

TEST(RefinementPoses, SplinesAndOvershootingEasingAreSampledBetweenTheKeys) {
  const Scene spline = scene_with(Interpolation::catmull_rom);
  const TimelineEvaluator timeline(spline);
  const std::vector<Pose> poses = refinement_poses(spline, timeline);
  EXPECT_EQ(poses.size(), 2u + 2u * kSamplesPerCurvedSegment);
  EXPECT_EQ(poses[2], timeline.pose_at(1.0 + 9.0 / (kSamplesPerCurvedSegment + 1)));

  Scene eased = scene_with(Interpolation::linear);
  eased.timeline.keys[1].ease.bezier = {0.3, -0.4, 0.7, 1.4};  // back-and-forth overshoot
  EXPECT_EQ(refinement_poses(eased, TimelineEvaluator(eased)).size(),
            2u + std::size_t(kSamplesPerCurvedSegment));
  eased.timeline.keys[1].ease.bezier = {0.42, 0.0, 0.58, 1.0};  // ease-in-out stays inside
  EXPECT_EQ(refinement_poses(eased, TimelineEvaluator(eased)).size(), 2u);
}

TEST(RefinementPoses, AtMostTheCapAndNoneForARestOnlyScene) {
  Scene many = scene_with(Interpolation::tcb);
  for (int k = 3; k < 40; ++k) {
    many.timeline.keys.push_back(
        key_with(10 * k, {{10.0 + k, 10}, {60, 10.0 + k}, {60, 50}, {10, 50.0 - k}}));
  }
  EXPECT_EQ(int(refinement_poses(many, TimelineEvaluator(many)).size()), kMaxRefinementPoses);

  Scene still = scene_with(Interpolation::linear);
  still.timeline.keys.resize(1);
  EXPECT_TRUE(refinement_poses(still, TimelineEvaluator(still)).empty());
}

}  // namespace
}  // namespace morphox
