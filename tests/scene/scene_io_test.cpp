// The loader as a whole: a scene file or string in, a Scene with its defaults and every problem
// out, in file order. Each section's reading, the YAML helpers and the cross-field checks have
// their own tests (read_*_test.cpp, yaml_reader_test.cpp, scene_validate_test.cpp).

#include "scene/scene_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "morphox/load.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;
using testing::expect_one_error;
using testing::load_test_scene;
const std::string& head = testing::square_scene_head;

TEST(SceneLoad, MinimalSceneAndDefaults) {
  SceneLoadResult r = load_test_scene(head);
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  EXPECT_EQ(s.file, "s.yaml");
  EXPECT_EQ(s.image, "/shots/a/star.png");
  EXPECT_EQ(s.image_location.line, 2);
  EXPECT_EQ(s.image_location.column, 8);
  ASSERT_EQ(s.cage.size(), 4u);
  EXPECT_EQ(s.cage[2], (Vec2{100, 100}));
  EXPECT_FALSE(s.canvas.size);
  EXPECT_EQ(s.coordinates.method, CoordinateMethod::mean_value);
  EXPECT_EQ(s.coordinates.mapping, Mapping::forward);
  EXPECT_EQ(s.coordinates.exterior, Exterior::deform);
  EXPECT_EQ(s.sampling.filter, Filter::adaptive);
  EXPECT_EQ(s.timeline.fps.numerator, 24);
  EXPECT_EQ(s.timeline.fps.denominator, 1);
  EXPECT_EQ(s.timeline.interpolation, Interpolation::linear);
  EXPECT_TRUE(s.timeline.keys.empty());
  EXPECT_EQ(s.timeline.frames, (std::vector<int>{1}));
  EXPECT_TRUE(s.output.path.empty());  // not given: only `render` needs it
  EXPECT_EQ(s.output.passes, (std::vector<Pass>{Pass::rgba}));
}

TEST(SceneLoad, FullDesignExample) {
  SceneLoadResult r = load_test_scene(R"(morphox: 1
image: star.png
canvas:
  size: [512, 256]
  offset: [3, -4.5]
  background: [0, 0.5, 1, 1]
cage: [[256, 40], [301, 180], [446, 186], [330, 272], [374, 410],
       [256, 326], [138, 410], [182, 272], [66, 186], [211, 180]]
coordinates:
  method: mean-value
  mapping: inverse
  exterior: clear
  mesh: {spacing: 4, tolerance: 0.001}
sampling: {filter: nearest}
timeline:
  fps: 24000/1001
  frames: 1-48
  interpolation: step
  keys:
    - frame: 1
      pose: rest
      interpolation: linear
    - frame: 48
      pose:
        from: rest
        circle: {center: [256, 256], radius: 180}
    - frame: 60
      pose: {from: previous, rotate: {degrees: 30, pivot: [256, 256]}, translate: [10, 0],
             scale: {by: [1.2, 1.0], pivot: [256, 256]}, move: {3: [5, -2]}}
    - frame: 72
      pose: [[250, 40], [301, 180], [446, 186], [330, 272], [374, 410],
             [256, 326], [138, 410], [182, 272], [66, 186], [211, 180]]
output:
  path: out/star.####.exr
  depth: float
  passes: [rgba]
)");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  EXPECT_EQ(s.canvas.size, (std::array<int, 2>{512, 256}));
  EXPECT_EQ(s.canvas.offset, (Vec2{3, -4.5}));
  EXPECT_EQ(s.canvas.background, (std::array<float, 4>{0, 0.5f, 1, 1}));
  EXPECT_EQ(s.cage.size(), 10u);
  EXPECT_EQ(s.coordinates.mapping, Mapping::inverse);
  EXPECT_EQ(s.coordinates.exterior, Exterior::clear);
  EXPECT_EQ(s.coordinates.mesh.spacing, 4.0);
  EXPECT_EQ(s.coordinates.mesh.tolerance, 0.001);
  EXPECT_EQ(s.sampling.filter, Filter::nearest);
  EXPECT_EQ(s.timeline.fps.numerator, 24000);
  EXPECT_EQ(s.timeline.fps.denominator, 1001);
  EXPECT_EQ(s.timeline.frames.size(), 48u);
  EXPECT_EQ(s.timeline.frames_spec, "1-48");
  EXPECT_EQ(s.timeline.interpolation, Interpolation::step);
  ASSERT_EQ(s.timeline.keys.size(), 4u);
  EXPECT_EQ(s.timeline.keys[0].interpolation, Interpolation::linear);
  EXPECT_EQ(s.timeline.keys[0].location.line, 20);
  EXPECT_EQ(s.timeline.keys[1].pose.operations.size(), 1u);
  const auto& ops = s.timeline.keys[2].pose.operations;
  EXPECT_EQ(s.timeline.keys[2].pose.base, PoseSpec::Base::previous);
  ASSERT_EQ(ops.size(), 4u);
  EXPECT_EQ(ops[0].kind, PoseOperation::Kind::rotate);
  EXPECT_EQ(ops[0].degrees, 30);
  EXPECT_EQ(ops[0].pivot, (Vec2{256, 256}));
  EXPECT_EQ(ops[1].kind, PoseOperation::Kind::translate);
  EXPECT_EQ(ops[2].kind, PoseOperation::Kind::scale);
  EXPECT_EQ(ops[2].factor, (Vec2{1.2, 1.0}));
  EXPECT_EQ(ops[3].kind, PoseOperation::Kind::move);
  ASSERT_EQ(ops[3].moves.size(), 1u);
  EXPECT_EQ(ops[3].moves[0].first, 3);
  EXPECT_EQ(ops[3].moves[0].second, (Vec2{5, -2}));
  EXPECT_EQ(s.timeline.keys[3].pose.base, PoseSpec::Base::vertices);
  EXPECT_EQ(s.output.path, "/shots/a/out/star.####.exr");
  EXPECT_EQ(s.output.depth, OutputDepth::float32);
}

TEST(SceneLoad, RelativePathsResolveAgainstBaseDir) {
  SceneLoadResult r =
      load_scene_string(head + "output: {path: ../renders/f.####.png}\n", "x", "/shots/a");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.image, "/shots/a/star.png");
  EXPECT_EQ(r.scene.output.path, "/shots/renders/f.####.png");
  r = load_scene_string("morphox: 1\nimage: /abs/img.png\ncage: [[0,0],[1,0],[0,1]]\n", "x", "dir");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.image, "/abs/img.png");
  r = load_scene_string(head, "x", ".");
  EXPECT_EQ(r.scene.image, "star.png");
}

TEST(SceneLoad, FileLoadingUsesTheFilesFolder) {
  auto dir =
      std::filesystem::temp_directory_path() / ("morphox_scene_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "shot");
  const std::string path = (dir / "shot" / "scene.yaml").string();
  std::ofstream(path) << head;
  SceneLoadResult r = load_scene_file(path);
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.base_dir, (dir / "shot").string());
  EXPECT_EQ(r.scene.image, (dir / "shot" / "star.png").string());
  std::filesystem::remove_all(dir);

  SceneLoadResult missing = load_scene_file((dir / "nope.yaml").string());
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].location.line, 0);
  EXPECT_NE(missing.errors[0].message.find("cannot read"), std::string::npos);
}

TEST(SceneLoad, DefaultFramesSpanTheKeys) {
  SceneLoadResult r = load_test_scene(head +
                                      "timeline:\n  keys:\n    - {frame: 3, pose: rest}\n"
                                      "    - {frame: 6, pose: rest}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.timeline.frames, (std::vector<int>{3, 4, 5, 6}));
}

TEST(SceneLoad, EveryChoiceIsAccepted) {
  SceneLoadResult r =
      load_test_scene(head +
                      "coordinates: {mapping: inverse}\nsampling: {filter: bicubic}\n"
                      "timeline:\n  interpolation: step\n  keys:\n"
                      "    - {frame: 1, pose: rest, interpolation: linear, ease: linear}\n");
  EXPECT_TRUE(r.ok()) << all_errors(r);
}

TEST(SceneErrors, InvalidYaml) {
  expect_one_error(head + "timeline: {fps: [24}\n", 4, 20, "invalid YAML");
}

TEST(SceneErrors, EmptyScene) {
  expect_one_error("", 1, 1, "empty");
}

TEST(SceneErrors, Version) {
  expect_one_error("morphox: 2\nimage: a.png\ncage: [[0, 0], [1, 0], [0, 1]]\n", 1, 10,
                   "version 2 is not supported");
  expect_one_error("image: a.png\ncage: [[0, 0], [1, 0], [0, 1]]\n", 1, 1,
                   "missing required key 'morphox'");
}

TEST(SceneErrors, EveryProblemIsReportedAtOnceInFileOrder) {
  SceneLoadResult r = load_test_scene(R"(morphox: 1
image: [a]
cage: [[0, 0], [1, 0]]
sampling: {filter: bilinear, filter: nearest}
timeline:
  fps: 0
  keys:
    - {frame: 2, pose: rest, colour: red}
    - {frame: 1, pose: [[0, 0]]}
output: {path: out.bmp}
)");
  std::vector<std::string> expected = {
      "s.yaml:2:8: error: image: expected text, got a list",
      "s.yaml:3:7: error: cage: needs at least 3 vertices, got 2",
      "s.yaml:4:30: error: duplicate key 'filter' in sampling (first given at line 4)",
      "s.yaml:6:8: error: timeline.fps: frame rate must be greater than 0, got '0'",
      "s.yaml:8:30: error: unknown key 'colour' in timeline.keys[0]",
      "s.yaml:9:15: error: timeline.keys[1].frame: key frames must increase strictly, but frame 1 "
      "follows frame 2",
      "s.yaml:9:24: error: timeline.keys[1].pose: has 1 vertices, but the cage has 2",
      "s.yaml:10:16: error: output.path: unsupported image format '.bmp'"};
  ASSERT_EQ(r.errors.size(), expected.size()) << all_errors(r);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(format_diagnostic(r.errors[i]).substr(0, expected[i].size()), expected[i])
        << all_errors(r);
  }
}

TEST(SceneLocations, LocationOfFallsBackToParents) {
  SceneLoadResult r = load_test_scene(head + "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n");
  ASSERT_TRUE(r.ok());
  SourceLocation frame = location_of(r.scene, "timeline.keys[0].frame");
  EXPECT_EQ(frame.line, 6);
  EXPECT_EQ(frame.column, 15);
  SourceLocation unknown = location_of(r.scene, "timeline.keys[0].ease");
  EXPECT_EQ(unknown.line, 6);
  EXPECT_EQ(unknown.column, 7);
  EXPECT_EQ(location_of(Scene{}, "cage").line, 0);
}

}  // namespace
}  // namespace morphox
