#include "scene/pose_ops.h"

#include <gtest/gtest.h>

namespace morphox {
namespace {

constexpr double tol = 1e-12;

void expect_near(Vec2 actual, Vec2 expected) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
}

PoseOperation op(PoseOperation::Kind kind) {
  PoseOperation o;
  o.kind = kind;
  return o;
}

TEST(PoseOpsRotate, NinetyDegreesIsCounterClockwiseOnScreen) {
  // y points down: (1, 0) is right of the origin, (0, -1) is above it. Turning right → up
  // is counter-clockwise as seen on screen.
  Scene scene;
  std::vector<Vec2> v{{1, 0}};
  PoseOperation r = op(PoseOperation::Kind::rotate);
  r.degrees = 90;
  r.pivot = Vec2{0, 0};
  apply_pose_operation(scene, r, v);
  expect_near(v[0], {0, -1});
}

TEST(PoseOpsRotate, DefaultPivotIsTheVertexCentroid) {
  Scene scene;
  std::vector<Vec2> v{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  PoseOperation r = op(PoseOperation::Kind::rotate);
  r.degrees = 90;
  apply_pose_operation(scene, r, v);
  expect_near(v[0], {0, 2});
  expect_near(v[1], {0, 0});
  expect_near(v[2], {2, 0});
  expect_near(v[3], {2, 2});
}

TEST(PoseOpsScale, AboutPivot) {
  Scene scene;
  std::vector<Vec2> v{{10, 10}, {20, 10}};
  PoseOperation s = op(PoseOperation::Kind::scale);
  s.factor = {2.0, 0.5};
  s.pivot = Vec2{10, 0};
  apply_pose_operation(scene, s, v);
  expect_near(v[0], {10, 5});
  expect_near(v[1], {30, 5});
}

TEST(PoseOpsTranslateAndMove, OffsetsVertices) {
  Scene scene;
  std::vector<Vec2> v{{0, 0}, {1, 0}, {1, 1}};
  PoseOperation t = op(PoseOperation::Kind::translate);
  t.offset = {10, -5};
  apply_pose_operation(scene, t, v);
  expect_near(v[2], {11, -4});
  PoseOperation m = op(PoseOperation::Kind::move);
  m.moves = {{1, {5, -2}}};
  apply_pose_operation(scene, m, v);
  expect_near(v[0], {10, -5});
  expect_near(v[1], {16, -7});
  expect_near(v[2], {11, -4});
}

TEST(PoseOpsCircle, EachVertexOntoTheCircleByItsAngle) {
  Scene scene;
  std::vector<Vec2> v{{110, 100}, {100, 50}, {97, 104}, {100, 100}};
  PoseOperation c = op(PoseOperation::Kind::circle);
  c.center = {100, 100};
  c.radius = 20;
  apply_pose_operation(scene, c, v);
  expect_near(v[0], {120, 100});
  expect_near(v[1], {100, 80});
  expect_near(v[2], {100 - 12, 100 + 16});  // direction (-3, 4)/5
  expect_near(v[3], {120, 100});            // at the centre: angle 0 by convention
}

TEST(PoseOpsRegular, KeepsOrientationAndStartsAtRotation) {
  Scene scene;
  // Clockwise on screen (positive signed area in y-down coordinates).
  std::vector<Vec2> v{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  PoseOperation r = op(PoseOperation::Kind::regular);
  r.center = {5, 5};
  r.radius = 1;
  r.degrees = 90;
  apply_pose_operation(scene, r, v);
  expect_near(v[0], {5, 4});  // 90° counter-clockwise on screen = straight up
  expect_near(v[1], {6, 5});  // clockwise on screen, like the input
  expect_near(v[2], {5, 6});
  expect_near(v[3], {4, 5});
}

TEST(PoseOpsGroup, OnlyGroupMembersMove) {
  Scene scene;
  scene.groups["arm"] = {1, 2};
  std::vector<Vec2> v{{0, 0}, {2, 0}, {2, 2}};
  PoseOperation t = op(PoseOperation::Kind::translate);
  t.offset = {1, 1};
  t.group = "arm";
  apply_pose_operation(scene, t, v);
  expect_near(v[0], {0, 0});
  expect_near(v[1], {3, 1});
  expect_near(v[2], {3, 3});
}

}  // namespace
}  // namespace morphox
