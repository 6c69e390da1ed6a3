#include "renderer/render/motion_blur.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "core/parallel.h"
#include "renderer/render/frame_renderer.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

// A square in a 64 × 48 pattern turning 90° with ARAP between frames 1 and 9.
Scene turning_scene() {
  Scene scene = testing::make_scene({{16, 8}, {48, 8}, {48, 40}, {16, 40}}, Exterior::clear);
  Key rest;
  rest.frame = 1;
  Key turned;
  turned.frame = 9;
  PoseOperation rotate;
  rotate.kind = PoseOperation::Kind::rotate;
  rotate.degrees = 90;
  turned.pose.operations.push_back(rotate);
  scene.timeline.keys = {rest, turned};
  scene.timeline.interpolation = Interpolation::arap;
  scene.timeline.frames = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  return scene;
}

TEST(MotionBlurTimes, CentredEvenSlicesOfTheShutter) {
  EXPECT_EQ(motion_blur_sample_times({0.5, 1}, 7.0), (std::vector<double>{7.0}));
  EXPECT_EQ(motion_blur_sample_times({0.0, 8}, 7.0), (std::vector<double>{7.0}));
  EXPECT_EQ(motion_blur_sample_times({0.5, 4}, 7.0),
            (std::vector<double>{6.8125, 6.9375, 7.0625, 7.1875}));
  const std::vector<double> full = motion_blur_sample_times({1.0, 5}, 2.0);
  EXPECT_DOUBLE_EQ(full.front(), 1.6);
  EXPECT_DOUBLE_EQ(full.back(), 2.4);
}

TEST(MotionBlur, OneSampleEqualsTheUnblurredFrame) {
  Scene scene = turning_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  const Image sharp = render_pose(prepared, prepared.timeline.pose_at(4.0));
  scene.output.motion_blur = {0.5, 1};
  EXPECT_TRUE(std::ranges::equal(
      render_frame(prepare_scene(scene, testing::pattern_image(64, 48)), 4.0).pixels(),
      sharp.pixels()));
  scene.output.motion_blur = {0.0, 8};  // closed shutter
  EXPECT_TRUE(std::ranges::equal(
      render_frame(prepare_scene(scene, testing::pattern_image(64, 48)), 4.0).pixels(),
      sharp.pixels()));
}

TEST(MotionBlur, AveragesTheSubFrameRendersInLinearLight) {
  Scene scene = turning_scene();
  scene.output.motion_blur = {0.8, 4};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  const Image blurred = render_frame(prepared, 5.0);
  std::vector<double> sum(blurred.pixels().size(), 0.0);
  for (double t : motion_blur_sample_times(scene.output.motion_blur, 5.0)) {
    const Image sub = render_pose(prepared, prepared.timeline.pose_at(t));
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += sub.pixels()[i];
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    worst = std::max(worst, std::abs(sum[i] / 4.0 - blurred.pixels()[i]));
  }
  EXPECT_LT(worst, 1e-6);
  // It differs from the sharp frame (the square moves during the shutter).
  const Image sharp = render_pose(prepared, prepared.timeline.pose_at(5.0));
  EXPECT_GT(testing::max_abs_difference(blurred, sharp), 0.05);
}

TEST(MotionBlur, AStillSceneIsUnchanged) {
  Scene scene = turning_scene();
  scene.timeline.keys.resize(1);
  scene.output.motion_blur = {0.5, 4};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  const Image sharp = render_pose(prepared, scene.cage);
  EXPECT_TRUE(std::ranges::equal(render_frame(prepared, 3.0).pixels(), sharp.pixels()));
}

TEST(MotionBlur, AFrameDoesNotDependOnFramesRenderedBeforeItOrThreads) {
  Scene scene = turning_scene();
  scene.output.motion_blur = {0.5, 3};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 48));
  std::vector<Image> in_order;
  for (int f : scene.timeline.frames) in_order.push_back(render_frame(prepared, f));
  const PreparedScene fresh = prepare_scene(scene, testing::pattern_image(64, 48));
  ThreadLimit serial(1);
  EXPECT_TRUE(std::ranges::equal(render_frame(fresh, 6).pixels(), in_order[5].pixels()));
  EXPECT_TRUE(std::ranges::equal(render_frame(fresh, 2).pixels(), in_order[1].pixels()));
}

}  // namespace
}  // namespace morphox
