#include "scene/timeline.h"

#include <gtest/gtest.h>

#include "scene/easing.h"
#include "scene/scene_io.h"

namespace morphox {
namespace {

Scene triangle_scene() {
  Scene scene;
  scene.cage = {{0, 0}, {10, 0}, {0, 10}};
  return scene;
}

Key key_at(int frame, PoseSpec pose) {
  Key key;
  key.frame = frame;
  key.pose = std::move(pose);
  return key;
}

PoseSpec explicit_pose(std::vector<Vec2> v) {
  PoseSpec p;
  p.base = PoseSpec::Base::vertices;
  p.vertices = std::move(v);
  return p;
}

PoseSpec translated(PoseSpec::Base base, Vec2 offset) {
  PoseSpec p;
  p.base = base;
  PoseOperation op;
  op.kind = PoseOperation::Kind::translate;
  op.offset = offset;
  p.operations.push_back(op);
  return p;
}

TEST(TimelineResolve, BasesAndOperations) {
  Scene scene = triangle_scene();
  scene.timeline.keys = {key_at(1, PoseSpec{}),
                         key_at(10, translated(PoseSpec::Base::rest, {5, 0})),
                         key_at(20, translated(PoseSpec::Base::previous, {0, 3})),
                         key_at(30, explicit_pose({{1, 1}, {2, 2}, {3, 4}}))};
  PoseSpec from_key = translated(PoseSpec::Base::key, {1, 0});
  from_key.base_key_frame = 10;
  scene.timeline.keys.push_back(key_at(40, from_key));
  auto poses = resolve_key_poses(scene);
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_EQ(poses[0], scene.cage);
  EXPECT_EQ(poses[1], (Pose{{5, 0}, {15, 0}, {5, 10}}));
  EXPECT_EQ(poses[2], (Pose{{5, 3}, {15, 3}, {5, 13}}));
  EXPECT_EQ(poses[3], (Pose{{1, 1}, {2, 2}, {3, 4}}));
  EXPECT_EQ(poses[4], (Pose{{6, 0}, {16, 0}, {6, 10}}));
}

TEST(TimelineResolve, OperationsApplyInFileOrder) {
  auto loaded = load_scene_string(R"(morphox: 1
image: a.png
cage: [[0, 0], [10, 0], [0, 10]]
timeline:
  keys:
    - {frame: 1, pose: {translate: [10, 0], rotate: {degrees: 90, pivot: [0, 0]}}}
    - {frame: 2, pose: {rotate: {degrees: 90, pivot: [0, 0]}, translate: [10, 0]}}
)");
  ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
  auto poses = resolve_key_poses(loaded.scene);
  // translate then rotate: (10,0) → (0,-10); rotate then translate: (0,0) → (10,0).
  EXPECT_NEAR(poses[0][0].x, 0, 1e-12);
  EXPECT_NEAR(poses[0][0].y, -10, 1e-12);
  EXPECT_NEAR(poses[1][0].x, 10, 1e-12);
  EXPECT_NEAR(poses[1][0].y, 0, 1e-12);
}

class TimelinePoseAt : public ::testing::Test {
 protected:
  void SetUp() override {
    scene = triangle_scene();
    scene.timeline.keys = {key_at(10, PoseSpec{}),
                           key_at(20, translated(PoseSpec::Base::rest, {10, 0})),
                           key_at(30, translated(PoseSpec::Base::rest, {10, 20}))};
    poses = resolve_key_poses(scene);
  }
  Scene scene;
  std::vector<Pose> poses;
};

TEST_F(TimelinePoseAt, KeysAreReproducedExactly) {
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(pose_at(scene, poses, scene.timeline.keys[k].frame), poses[k]);
  }
}

TEST_F(TimelinePoseAt, HoldsOutsideTheKeyRange) {
  EXPECT_EQ(pose_at(scene, poses, -100), poses[0]);
  EXPECT_EQ(pose_at(scene, poses, 9.5), poses[0]);
  EXPECT_EQ(pose_at(scene, poses, 31), poses[2]);
  EXPECT_EQ(pose_at(scene, poses, 1e6), poses[2]);
}

TEST_F(TimelinePoseAt, LinearMidpoints) {
  EXPECT_EQ(pose_at(scene, poses, 15)[0], (Vec2{5, 0}));
  EXPECT_EQ(pose_at(scene, poses, 25)[1], (Vec2{20, 10}));
  Pose quarter = pose_at(scene, poses, 12.5);
  EXPECT_DOUBLE_EQ(quarter[2].x, 2.5);
  EXPECT_DOUBLE_EQ(quarter[2].y, 10);
}

TEST_F(TimelinePoseAt, StepHoldsTheLeftKeyUntilTheNext) {
  scene.timeline.interpolation = Interpolation::step;
  EXPECT_EQ(pose_at(scene, poses, 19.99), poses[0]);
  EXPECT_EQ(pose_at(scene, poses, 20), poses[1]);
  EXPECT_EQ(pose_at(scene, poses, 29), poses[1]);
}

TEST_F(TimelinePoseAt, KeyInterpolationOverridesTheDefaultForItsSegment) {
  scene.timeline.keys[1].interpolation = Interpolation::step;
  EXPECT_EQ(pose_at(scene, poses, 15)[0], (Vec2{5, 0}));  // segment 0: default linear
  EXPECT_EQ(pose_at(scene, poses, 25), poses[1]);         // segment 1: step
}

TEST_F(TimelinePoseAt, EasingShapesTheSegmentLocalTime) {
  scene.timeline.keys[0].ease = *easing_from_keyword("ease-in");
  const double s = apply_easing(scene.timeline.keys[0].ease, 0.25);
  EXPECT_LT(s, 0.25);
  EXPECT_DOUBLE_EQ(pose_at(scene, poses, 12.5)[0].x, 10 * s);
  EXPECT_NEAR(pose_at(scene, poses, 15)[0].x, 10 * apply_easing(scene.timeline.keys[0].ease, 0.5),
              1e-12);
}

TEST(TimelinePoseAtEmpty, NoKeysHoldsTheRestCage) {
  Scene scene = triangle_scene();
  EXPECT_EQ(pose_at(scene, resolve_key_poses(scene), 5), scene.cage);
}

}  // namespace
}  // namespace morphox
