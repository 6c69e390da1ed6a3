// PoseTimeline (include/morphox/poses.h): the poses the renderer deforms to, for any frame.
#include "morphox/poses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "morphox/load.h"
#include "scene/layers.h"
#include "scene/timeline.h"

namespace morphox {
namespace {

const std::string kExamples = std::string(MORPHOX_SOURCE_DIR) + "/examples/";

TEST(ApiPoses, TheTimelinesPosesForEveryInterpolation) {
  // Every interpolation gives the keys at their frames, holds the first and last key outside
  // them, and moves between them.
  for (const char* file :
       {"01_star_to_circle/scene.yaml", "04_spin/arap.yaml", "06_eased_star/scene.yaml"}) {
    const Scene scene = load_scene(kExamples + file);
    const PoseTimeline poses(scene);
    const std::vector<Pose> keys = resolve_key_poses(scene);
    ASSERT_GE(keys.size(), 2u) << file;
    const double first = scene.timeline.keys.front().frame;
    const double last = scene.timeline.keys.back().frame;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      EXPECT_EQ(poses.pose_at(scene.timeline.keys[k].frame), keys[k]) << file << " key " << k;
    }
    EXPECT_EQ(poses.pose_at(first - 3.0), keys.front()) << file;
    EXPECT_EQ(poses.pose_at(last + 1000.0), keys.back()) << file;
    const Pose between = poses.pose_at(0.5 * (first + scene.timeline.keys[1].frame));
    ASSERT_EQ(between.size(), scene.cage.size()) << file;
    EXPECT_NE(between, keys[0]) << file;
    EXPECT_NE(between, keys[1]) << file;
  }
}

TEST(ApiPoses, KeysAreExactCopiesShareAndThreadsAgree) {
  const Scene scene = load_scene(kExamples + "04_spin/arap.yaml");
  const PoseTimeline poses(scene);
  const PoseTimeline copy = poses;
  const std::vector<Pose> keys = resolve_key_poses(scene);
  ASSERT_EQ(keys.size(), scene.timeline.keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    EXPECT_EQ(copy.pose_at(scene.timeline.keys[k].frame), keys[k]) << k;
  }
  std::vector<Pose> seen(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    threads.emplace_back([&, i] { seen[i] = poses.pose_at(13.5); });
  }
  for (std::thread& t : threads) t.join();
  for (const Pose& pose : seen) EXPECT_EQ(pose, copy.pose_at(13.5));
}

TEST(ApiPoses, NoKeysNoPose) {
  EXPECT_TRUE(PoseTimeline(Scene{}).pose_at(1).empty());
}

TEST(ApiPoses, LayerPosesPlaceEachLayerOnTheCanvasWithItsParentsMotion) {
  const Scene shot = load_scene(kExamples + "08_shot/scene.yaml");
  const LayerPoses poses(shot);
  ASSERT_EQ(poses.layers(), (std::vector<std::string>{"plate", "arm", "body", "head"}));
  const PoseTimeline body(layer_scene(shot, 2));
  const PoseTimeline arm(layer_scene(shot, 1));
  for (double frame : {1.0, 17.5, 48.0}) {
    const std::vector<Pose> cages = poses.cages_at(frame);
    ASSERT_EQ(cages.size(), 4u);
    // The plate: its image's rectangle, where it lies (offset 0).
    ASSERT_EQ(cages[0].size(), 4u);
    EXPECT_EQ(cages[0][2], (Vec2{640, 360}));
    // The body, a root: its own pose plus its keyed offset.
    const Vec2 offset = value_at(shot.layers[2].offset, frame);
    const Pose own = body.pose_at(frame);
    ASSERT_EQ(cages[2].size(), own.size());
    for (std::size_t k = 0; k < own.size(); ++k) {
      EXPECT_NEAR(cages[2][k].x, own[k].x + offset.x, 1e-9);
      EXPECT_NEAR(cages[2][k].y, own[k].y + offset.y, 1e-9);
    }
  }
  // At frame 1 and 48 the body is at rest, so its map carries the arm by the identity: the
  // arm's own pose plus its offset and the body's.
  for (double frame : {1.0, 48.0}) {
    const Pose own = arm.pose_at(frame);
    const Vec2 offset =
        value_at(shot.layers[1].offset, frame) + value_at(shot.layers[2].offset, frame);
    const Pose cage = poses.cages_at(frame)[1];
    for (std::size_t k = 0; k < own.size(); ++k) {
      EXPECT_NEAR(cage[k].x, own[k].x + offset.x, 1e-9) << frame;
      EXPECT_NEAR(cage[k].y, own[k].y + offset.y, 1e-9) << frame;
    }
  }
  // Squashed at frame 12, the body carries the arm off its own pose.
  const Pose squashed = poses.cages_at(12)[1];
  const Vec2 offset = value_at(shot.layers[1].offset, 12.0) + value_at(shot.layers[2].offset, 12.0);
  EXPECT_GT(std::abs(squashed[2].y - (arm.pose_at(12)[2].y + offset.y)), 1.0);
  EXPECT_THROW(LayerPoses(load_scene(kExamples + "01_star_to_circle/scene.yaml")),
               std::invalid_argument);
}

}  // namespace
}  // namespace morphox
