// Cross-field validation: the cage is a simple polygon, references (group members, open edges,
// vertices of moves and poses, groups, earlier keys) exist, key frames increase, the method's
// and mapping's restrictions hold, and key poses stay in range. Each rule is checked on scenes
// built in code (its message, and the field it is located at through Scene::locations) and,
// where the loader matters, on scenes loaded from text. Checks that depend on a field the
// loader could not parse are skipped.

#include "scene/scene_validate.h"

#include <gtest/gtest.h>

#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;
using testing::expect_one_error;
using testing::load_test_scene;
const std::string& head = testing::square_scene_head;

// A 100 px square cage built in code, in file s.yaml, nothing recorded in `locations`.
Scene square_scene() {
  Scene scene;
  scene.file = "s.yaml";
  scene.cage = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  return scene;
}

Key key_at(int frame, PoseSpec pose = {}) {
  Key key;
  key.frame = frame;
  key.pose = std::move(pose);
  return key;
}

PoseSpec pose_from(PoseSpec::Base base, int key_frame = 0) {
  PoseSpec pose;
  pose.base = base;
  pose.base_key_frame = key_frame;
  return pose;
}

PoseSpec pose_of(std::vector<Vec2> vertices) {
  PoseSpec pose = pose_from(PoseSpec::Base::vertices);
  pose.vertices = std::move(vertices);
  return pose;
}

PoseSpec pose_with(PoseOperation op) {
  PoseSpec pose;
  pose.operations.push_back(std::move(op));
  return pose;
}

// validate_scene's diagnostics, formatted, one per line.
std::string validated(const Scene& scene, const UnparsedPaths& unparsed = {}) {
  std::string out;
  for (const Diagnostic& d : validate_scene(scene, unparsed)) out += format_diagnostic(d) + "\n";
  return out;
}

// ---- the cage ----

TEST(SceneValidate, CageProblems) {
  expect_one_error("morphox: 1\nimage: a.png\ncage: [[0, 0], [1, 0]]\n", 3, 7,
                   "needs at least 3 vertices, got 2");
  expect_one_error("morphox: 1\nimage: a.png\ncage: [[0, 0], [10, 10], [10, 0], [0, 10]]\n", 3, 7,
                   "edges 0 (vertex 0 → 1) and 2 (vertex 2 → 3)");
  expect_one_error("morphox: 1\nimage: a.png\ncage: [[0, 0], [10, 0], [0, 10], [10, 0]]\n", 3, 7,
                   "vertices 1 and 3 are both at (10, 0)");
  expect_one_error("morphox: 1\nimage: a.png\ncage: [[0, 0], [5, 5], [10, 10]]\n", 3, 7,
                   "not a simple polygon");
  // A malformed cage is reported once, not again as "too few vertices".
  expect_one_error("morphox: 1\nimage: a.png\ncage: [[0, 0], [1], [0, 1]]\n", 3, 16,
                   "cage[1]: expected a point [x, y], got a list of 1 values");
}

TEST(SceneValidate, TheLastEdgeIsNamedAsRunningBackToVertexZero) {
  Scene scene = square_scene();
  scene.cage.push_back({0, 150});  // edge 4 runs from (0, 150) down through vertex 3 to vertex 0
  scene.locations["cage"] = {3, 7};
  EXPECT_EQ(validated(scene),
            "s.yaml:3:7: error: cage: is not a simple polygon: edges 2 (vertex 2 → 3) and 4 "
            "(vertex 4 → 0) cross, touch or overlap\n");
}

// Collinear vertices are caught as overlapping edges first; only an area that rounds to 0
// reaches this rule.
TEST(SceneValidate, ACageWhoseAreaIsZeroIsRefused) {
  Scene scene = square_scene();
  scene.cage = {{0, 0}, {1e-170, 0}, {0, 1e-170}};
  EXPECT_EQ(validated(scene), "s.yaml: error: cage: encloses no area (all vertices on one line)\n");
}

TEST(SceneValidate, ChecksThatNeedTheCageWaitForAParsedOne) {
  Scene scene = square_scene();
  scene.cage.resize(2);
  scene.groups["arm"] = {9};
  scene.coordinates.green.open_edges = {7};
  PoseOperation move;
  move.kind = PoseOperation::Kind::move;
  move.moves = {{9, Vec2{1, 0}}};
  scene.timeline.keys = {key_at(1, pose_of({{0, 0}})), key_at(2, pose_with(move))};
  EXPECT_EQ(validated(scene, {"cage"}), "");
  EXPECT_NE(validated(scene), "");  // the same scene with its cage parsed
}

// ---- traced cages ----

TEST(SceneValidate, APendingTracedCageIsNotCheckedAsAnEmptyCage) {
  Scene scene = square_scene();
  scene.cage.clear();
  scene.cage_trace.emplace();
  scene.groups["arm"] = {40};  // the traced cage's count is not known yet
  EXPECT_EQ(validated(scene), "");
}

TEST(SceneValidate, AnExplicitPoseOfATracedCageNeedsItsFixedCount) {
  Scene scene = square_scene();
  scene.cage.clear();
  scene.cage_trace.emplace();
  scene.timeline.keys = {key_at(1, pose_of({{0, 0}, {1, 0}, {0, 1}}))};
  scene.locations["timeline.keys[0].pose"] = {8, 24};
  EXPECT_EQ(validated(scene),
            "s.yaml:8:24: error: timeline.keys[0].pose: lists 3 vertices, but the traced cage's "
            "count is not fixed; set cage.trace.vertices: 3\n");
  scene.cage_trace->vertices = 5;
  EXPECT_EQ(validated(scene),
            "s.yaml:8:24: error: timeline.keys[0].pose: lists 3 vertices, but cage.trace.vertices "
            "is 5\n");
  scene.cage_trace->vertices = 3;
  EXPECT_EQ(validated(scene), "");
}

// ---- references ----

TEST(SceneValidate, GroupsOutOfRangeAndUnknownGroupNames) {
  SceneLoadResult r =
      load_test_scene(head +
                      "groups: {arm: [0, 9]}\n"
                      "timeline:\n  keys:\n"
                      "    - {frame: 1, pose: {translate: {by: [1, 0], group: leg}}}\n");
  std::string text = all_errors(r);
  EXPECT_EQ(r.errors.size(), 2u) << text;
  EXPECT_NE(text.find("s.yaml:4:19: error: groups.arm: vertex 9 does not exist"), std::string::npos)
      << text;
  EXPECT_NE(text.find("s.yaml:7:56: error: timeline.keys[0].pose.translate: group 'leg' is not "
                      "defined"),
            std::string::npos)
      << text;
}

TEST(SceneValidate, ANegativeGroupMemberIsNoVertex) {
  Scene scene = square_scene();
  scene.groups["arm"] = {0, -1};
  scene.locations["groups.arm[1]"] = {4, 19};
  EXPECT_EQ(validated(scene),
            "s.yaml:4:19: error: groups.arm: vertex -1 does not exist (the cage has 4 vertices, 0 "
            "to 3)\n");
}

TEST(SceneValidate, GreenOpenEdgesOutOfRange) {
  SceneLoadResult r = load_test_scene(head + "coordinates:\n  green: {open_edges: [1, 4]}\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(r.errors[0].location.line, 5);
  EXPECT_EQ(r.errors[0].location.column, 27);
  EXPECT_NE(r.errors[0].message.find("edge 4 does not exist"), std::string::npos);
}

TEST(SceneValidate, AnOpenEdgeIsListedOnce) {
  Scene scene = square_scene();
  scene.coordinates.green.open_edges = {1, 3, 1, -1};
  scene.locations["coordinates.green.open_edges[2]"] = {5, 30};
  scene.locations["coordinates.green.open_edges[3]"] = {5, 33};
  EXPECT_EQ(validated(scene),
            "s.yaml:5:30: error: coordinates.green.open_edges: edge 1 is listed twice\n"
            "s.yaml:5:33: error: coordinates.green.open_edges: edge -1 does not exist (the cage "
            "has 4 edges, 0 to 3)\n");
}

TEST(SceneValidate, PoseVertexCountDiffersFromCage) {
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: [[0, 0], [1, 0], [0, 1]]}\n",
                   6, 24, "has 3 vertices, but the cage has 4");
}

TEST(SceneValidate, PoseReferences) {
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: {move: {4: [1, 1]}}}\n", 6,
                   32, "vertex 4 does not exist (the cage has 4 vertices, 0 to 3)");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: previous}\n", 6, 24,
                   "'previous' on the first key");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: {from: previous}}\n", 6, 31,
                   "'previous' on the first key");
}

TEST(SceneValidate, FromKeyMustNameAnEarlierKey) {
  SceneLoadResult r =
      load_test_scene(head + "timeline:\n  keys:\n    - {frame: 1, pose: {from: key 3}}\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_NE(all_errors(r).find("names no earlier key"), std::string::npos);
}

// Neither a later key nor the key itself can be a pose's starting point.
TEST(SceneValidate, FromKeyCountsOnlyTheKeysBeforeIt) {
  Scene scene = square_scene();
  scene.timeline.keys = {key_at(1, pose_from(PoseSpec::Base::key, 9)),
                         key_at(5, pose_from(PoseSpec::Base::key, 5)),
                         key_at(9, pose_from(PoseSpec::Base::key, 1))};
  scene.locations["timeline.keys[0].pose.from"] = {6, 31};
  scene.locations["timeline.keys[1].pose.from"] = {7, 31};
  EXPECT_EQ(validated(scene),
            "s.yaml:6:31: error: timeline.keys[0].pose: 'key 9' names no earlier key (keys can "
            "only start from keys before them)\n"
            "s.yaml:7:31: error: timeline.keys[1].pose: 'key 5' names no earlier key (keys can "
            "only start from keys before them)\n");
}

TEST(SceneValidate, MoveInAGroupOnlyNamesMembers) {
  SceneLoadResult r =
      load_test_scene(head +
                      "groups: {arm: [1, 2]}\n"
                      "timeline:\n  keys:\n"
                      "    - {frame: 1, pose: {move: {group: arm, 1: [1, 0], 0: [2, 0]}}}\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_NE(all_errors(r).find("vertex 0 is not in group 'arm'"), std::string::npos)
      << all_errors(r);
}

TEST(SceneValidate, AMoveIsLocatedAtItsVertex) {
  Scene scene = square_scene();
  PoseOperation move;
  move.kind = PoseOperation::Kind::move;
  move.moves = {{1, Vec2{1, 0}}, {-2, Vec2{0, 1}}};
  scene.timeline.keys = {key_at(1, pose_with(move))};
  scene.locations["timeline.keys[0].pose.move.-2"] = {6, 40};
  EXPECT_EQ(validated(scene),
            "s.yaml:6:40: error: timeline.keys[0].pose.move: vertex -2 does not exist (the cage "
            "has 4 vertices, 0 to 3)\n");
}

// The loader marks a malformed pose unparsed after reporting it; nothing more is said about it.
TEST(SceneValidate, AnUnparsedPoseIsNotChecked) {
  Scene scene = square_scene();
  PoseSpec pose = pose_of({{0, 0}});
  pose.base = PoseSpec::Base::previous;
  PoseOperation op;
  op.group = "nowhere";
  pose.operations.push_back(op);
  scene.timeline.keys = {key_at(1, pose)};
  EXPECT_NE(validated(scene), "");
  EXPECT_EQ(validated(scene, {"timeline.keys[0].pose"}), "");
}

// ---- keys ----

TEST(SceneValidate, KeyFramesMustIncreaseStrictly) {
  expect_one_error(head +
                       "timeline:\n  keys:\n    - {frame: 5, pose: rest}\n"
                       "    - {frame: 5, pose: rest}\n",
                   7, 15, "frame 5 follows frame 5");
  expect_one_error(head +
                       "timeline:\n  keys:\n    - {frame: 5, pose: rest}\n"
                       "    - {frame: 2, pose: rest}\n",
                   7, 15, "must increase strictly");
}

// A key whose frame (or whole map) was malformed holds a meaningless frame number: the next key
// is compared with the last well-formed one instead.
TEST(SceneValidate, KeyOrderSkipsKeysThatWereNotRead) {
  Scene scene = square_scene();
  scene.timeline.keys = {key_at(5), key_at(1), key_at(6)};
  EXPECT_EQ(validated(scene, {"timeline.keys[1].frame"}), "");
  EXPECT_EQ(validated(scene, {"timeline.keys[1]"}), "");
  scene.timeline.keys[2].frame = 3;
  scene.locations["timeline.keys[2].frame"] = {9, 15};
  EXPECT_EQ(validated(scene, {"timeline.keys[1].frame"}),
            "s.yaml:9:15: error: timeline.keys[2].frame: key frames must increase strictly, but "
            "frame 3 follows frame 5\n");
}

// ---- method, mapping and passes ----

TEST(SceneValidate, GreenRefusesExteriorDeformAndInverseMapping) {
  SceneLoadResult ok =
      load_test_scene(head + "coordinates: {method: green, green: {open_edges: [1]}}\n");
  EXPECT_TRUE(ok.ok()) << all_errors(ok);
  EXPECT_EQ(ok.scene.coordinates.exterior, Exterior::clear);
  SceneLoadResult r =
      load_test_scene(head + "coordinates: {method: green, exterior: deform, mapping: inverse}\n");
  ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
  EXPECT_NE(all_errors(r).find("'deform' is not available for green"), std::string::npos);
  EXPECT_NE(all_errors(r).find("'inverse' is not available for green"), std::string::npos);
}

TEST(SceneValidate, EveryDataPassNeedsTheForwardMapping) {
  Scene scene = square_scene();
  scene.coordinates.mapping = Mapping::inverse;
  scene.output.passes = {Pass::rgba, Pass::st, Pass::coverage, Pass::motion};
  for (int i = 0; i < 4; ++i) {
    scene.locations["output.passes[" + std::to_string(i) + "]"] = {5, 20 + 6 * i};
  }
  const std::string why =
      "' needs coordinates.mapping: forward (the inverse mapping has no mesh to take it from)\n";
  EXPECT_EQ(validated(scene), "s.yaml:5:26: error: output.passes: pass 'st" + why +
                                  "s.yaml:5:32: error: output.passes: pass 'coverage" + why +
                                  "s.yaml:5:38: error: output.passes: pass 'motion" + why);
  scene.output.passes = {Pass::rgba};
  EXPECT_EQ(validated(scene), "");
}

// ---- key poses in range ----

// Resolving poses needs consistent keys, groups and counts: with any other problem (or a field
// not read) the range check is left out.
TEST(SceneValidate, KeyPosesAreRangeCheckedOnlyWhenAllElseIsClean) {
  Scene scene = square_scene();
  PoseOperation scale;
  scale.kind = PoseOperation::Kind::scale;
  scale.factor = {9e5, 9e5};
  scale.pivot = Vec2{0, 0};
  scene.timeline.keys = {key_at(1), key_at(9, pose_with(scale))};
  EXPECT_EQ(validated(scene),
            "s.yaml: error: timeline.keys[1].pose: moves cage vertex 1 to (9e+07, 0), out of range "
            "(a pose must stay within ±1000000 px)\n");
  EXPECT_EQ(validated(scene, {"canvas.size"}), "");
  scene.groups["arm"] = {7};
  EXPECT_EQ(validated(scene),
            "s.yaml: error: groups.arm: vertex 7 does not exist (the cage has 4 vertices, 0 to "
            "3)\n");
}

TEST(SceneValidate, WorksOnScenesBuiltInCode) {
  Scene scene;
  scene.cage = {{0, 0}, {1, 0}};
  auto errors = validate_scene(scene);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].location.line, 0);
  scene.cage.push_back({0, 1});
  EXPECT_TRUE(validate_scene(scene).empty());
  scene.sampling.filter = Filter::bicubic;  // every filter is accepted
  EXPECT_TRUE(validate_scene(scene).empty());
}

}  // namespace
}  // namespace morphox
