// PoseTimeline (include/morphox/poses.h): the poses the renderer deforms to, for any frame.
#include "morphox/poses.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "morphox/load.h"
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

}  // namespace
}  // namespace morphox
