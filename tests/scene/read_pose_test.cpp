// A key's `pose:`: rest, previous, a vertex list, or a map of `from:` and operations (translate,
// rotate, scale, move, circle, regular) with their fields. References (vertex indices, groups,
// earlier keys) are checked by validation (scene_validate_test.cpp), not here.

#include <gtest/gtest.h>

#include "tests/scene/scene_text.h"
#include "tests/scene/section_reader.h"

namespace morphox {
namespace {

using testing::all_errors;
using testing::expect_one_error;
using testing::load_test_scene;
using testing::SectionRead;
const std::string& head = testing::square_scene_head;

struct PoseRead {
  PoseSpec pose;
  SectionRead read;
};

// read_pose on the value of `pose:` in `yaml`, with the path "pose".
PoseRead read_pose_text(const std::string& yaml) {
  PoseRead out;
  out.read = testing::read_section(yaml, [&](yaml_io::Reader& r, const yaml_io::Entry& e) {
    yaml_io::read_pose(r, e, "pose", out.pose);
  });
  return out;
}

TEST(ReadPose, RestAndPreviousAreWords) {
  const PoseRead rest = read_pose_text("pose: rest\n");
  EXPECT_EQ(rest.pose.base, PoseSpec::Base::rest);
  EXPECT_EQ(rest.pose.location.column, 7);
  EXPECT_EQ(read_pose_text("pose: previous\n").pose.base, PoseSpec::Base::previous);
}

TEST(ReadPose, AListIsTheVerticesThemselves) {
  const PoseRead read = read_pose_text("pose: [[1, 2], [3, 4], [5, 6]]\n");
  ASSERT_TRUE(read.read.errors.empty()) << read.read.messages();
  EXPECT_EQ(read.pose.base, PoseSpec::Base::vertices);
  EXPECT_EQ(read.pose.vertices, (std::vector<Vec2>{{1, 2}, {3, 4}, {5, 6}}));
  EXPECT_TRUE(read.pose.operations.empty());
}

TEST(ReadPose, AnyOtherWordIsRefused) {
  const PoseRead read = read_pose_text("pose: resting\n");
  EXPECT_EQ(read.read.messages(),
            "s.yaml:1:7: error: pose: expected rest, previous, a list of vertices or a map of "
            "operations, got 'resting'\n");
  EXPECT_TRUE(read.read.unparsed.contains("pose"));
}

TEST(ReadPose, FromKeyIsParsed) {
  SceneLoadResult r = load_test_scene(head +
                                      "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n"
                                      "    - {frame: 5, pose: {from: key 1, translate: [1, 0]}}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.timeline.keys[1].pose.base, PoseSpec::Base::key);
  EXPECT_EQ(r.scene.timeline.keys[1].pose.base_key_frame, 1);
}

TEST(ReadPose, FromKeyTakesAnyWholeFrameAfterSpaces) {
  EXPECT_EQ(read_pose_text("pose: {from: key   12}\n").pose.base_key_frame, 12);
  EXPECT_EQ(read_pose_text("pose: {from: key -3}\n").pose.base_key_frame, -3);
  const PoseRead read = read_pose_text("pose: {from: key 2.5}\n");
  EXPECT_EQ(read.read.messages(),
            "s.yaml:1:14: error: pose.from: expected rest, previous or 'key N' (N = a key's "
            "frame), got 'key 2.5'\n");
  EXPECT_EQ(read.pose.base, PoseSpec::Base::rest);
}

TEST(ReadPose, PoseReferences) {
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: {move: {x: [1, 1]}}}\n", 6,
                   32, "keys must be vertex indices");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: {from: somewhere}}\n", 6, 31,
                   "expected rest, previous or 'key N'");
}

TEST(ReadPose, PoseOperationDetails) {
  SceneLoadResult r = load_test_scene(head + R"(timeline:
  keys:
    - frame: 1
      pose:
        scale: {by: 2}
        translate: {by: [1, 2]}
        circle: {center: [50, 50], radius: 10}
    - {frame: 2, pose: {from: previous}}
    - {frame: 3, pose: previous, ease: linear}
)");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const auto& ops = r.scene.timeline.keys[0].pose.operations;
  ASSERT_EQ(ops.size(), 3u);
  EXPECT_EQ(ops[0].factor, (Vec2{2, 2}));
  EXPECT_FALSE(ops[0].pivot);
  EXPECT_EQ(ops[1].offset, (Vec2{1, 2}));
  EXPECT_EQ(ops[2].radius, 10);
  EXPECT_EQ(ops[2].location.line, 10);
  EXPECT_EQ(r.scene.timeline.keys[1].pose.base, PoseSpec::Base::previous);
  EXPECT_EQ(r.scene.timeline.keys[2].pose.base, PoseSpec::Base::previous);
}

TEST(ReadPose, AnUnknownOperationListsTheKnownOnes) {
  EXPECT_EQ(read_pose_text("pose: {spin: 3}\n").read.messages(),
            "s.yaml:1:8: error: unknown key 'spin' in pose (expected one of: from, translate, "
            "rotate, scale, move, circle, regular)\n");
}

TEST(ReadPose, TranslateByNeedsItsOffset) {
  const PoseRead grouped = read_pose_text("pose: {translate: {by: [1, 2], group: arm}}\n");
  ASSERT_EQ(grouped.pose.operations.size(), 1u) << grouped.read.messages();
  EXPECT_EQ(grouped.pose.operations[0].offset, (Vec2{1, 2}));
  EXPECT_EQ(grouped.pose.operations[0].group, "arm");
  EXPECT_EQ(read_pose_text("pose: {translate: {group: arm}}\n").read.messages(),
            "s.yaml:1:19: error: missing required key 'by' in pose.translate\n");
}

TEST(ReadPose, RotateTakesDegreesPivotAndGroup) {
  const PoseRead read =
      read_pose_text("pose: {rotate: {degrees: -30, pivot: [5, 6], group: arm}}\n");
  ASSERT_EQ(read.pose.operations.size(), 1u) << read.read.messages();
  const PoseOperation& op = read.pose.operations[0];
  EXPECT_EQ(op.kind, PoseOperation::Kind::rotate);
  EXPECT_EQ(op.degrees, -30.0);
  EXPECT_EQ(op.pivot, (Vec2{5, 6}));
  EXPECT_EQ(op.group, "arm");
}

TEST(ReadPose, MoveKeysAreVertexIndicesOrTheGroup) {
  const PoseRead read = read_pose_text("pose:\n  move: {group: arm, 0: [1, 2], 3: [0, -1]}\n");
  ASSERT_EQ(read.pose.operations.size(), 1u) << read.read.messages();
  const PoseOperation& op = read.pose.operations[0];
  EXPECT_EQ(op.group, "arm");
  EXPECT_EQ(op.moves, (std::vector<std::pair<int, Vec2>>{{0, Vec2{1, 2}}, {3, Vec2{0, -1}}}));
  // A move is located at its vertex index, which validation uses for "does not exist".
  EXPECT_EQ(read.read.scene.locations.at("pose.move.3").line, 2);
  EXPECT_EQ(read.read.scene.locations.at("pose.move.3").column, 33);
}

TEST(ReadPose, AMoveOffsetIsAPoint) {
  EXPECT_EQ(read_pose_text("pose: {move: {1: [x, 0]}}\n").read.messages(),
            "s.yaml:1:19: error: pose.move.1.offset[0]: expected a number, got 'x'\n");
}

TEST(ReadPose, CircleAndRegularNeedACenterAndARadius) {
  EXPECT_EQ(read_pose_text("pose: {circle: {radius: 3}}\n").read.messages(),
            "s.yaml:1:16: error: missing required key 'center' in pose.circle\n");
  EXPECT_EQ(read_pose_text("pose: {regular: {center: [0, 0]}}\n").read.messages(),
            "s.yaml:1:17: error: missing required key 'radius' in pose.regular\n");
}

TEST(ReadPose, OnlyRegularTakesARotation) {
  const PoseRead regular =
      read_pose_text("pose: {regular: {center: [1, 2], radius: 3, rotation: 15}}\n");
  ASSERT_EQ(regular.pose.operations.size(), 1u) << regular.read.messages();
  EXPECT_EQ(regular.pose.operations[0].degrees, 15.0);
  EXPECT_EQ(regular.pose.operations[0].center, (Vec2{1, 2}));
  EXPECT_EQ(regular.pose.operations[0].radius, 3.0);
  EXPECT_EQ(
      read_pose_text("pose: {circle: {center: [1, 2], radius: 3, rotation: 15}}\n").read.messages(),
      "s.yaml:1:44: error: unknown key 'rotation' in pose.circle (expected one of: center, "
      "radius, group)\n");
}

TEST(ReadPose, ARadiusIsGreaterThanZero) {
  expect_one_error(head +
                       "timeline:\n  keys:\n    - {frame: 1, pose: {circle: {center: [0, 0], "
                       "radius: 0}}}\n",
                   6, 58, "must be greater than 0");
}

// Validation skips the checks of an unparsed pose (its vertex count, its references).
TEST(ReadPose, ABadOperationIsLeftOutAndMarksThePoseUnparsed) {
  const PoseRead read = read_pose_text("pose: {translate: [1, 2], rotate: {degrees: x}}\n");
  EXPECT_EQ(read.read.messages(),
            "s.yaml:1:45: error: pose.rotate.degrees: expected a number, got 'x'\n");
  ASSERT_EQ(read.pose.operations.size(), 1u);
  EXPECT_EQ(read.pose.operations[0].kind, PoseOperation::Kind::translate);
  EXPECT_TRUE(read.read.unparsed.contains("pose"));
}

}  // namespace
}  // namespace morphox
