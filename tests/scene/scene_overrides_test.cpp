// `--set KEY=VALUE` overrides applied by the scene loader.

#include <gtest/gtest.h>

#include "scene/scene_io.h"
#include "scene/scene_overrides.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

const std::string kScene =
    "morphox: 1\n"
    "image: star.png\n"
    "cage: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
    "coordinates:\n"
    "  method: mean-value\n"
    "timeline:\n"
    "  frames: 1-10\n"
    "  keys:\n"
    "    - {frame: 1, pose: rest}\n"
    "    - {frame: 10, pose: {from: rest, translate: [5, 0]}}\n"
    "output: {path: out/a.####.png}\n";

SceneLoadResult load(const std::vector<std::string>& overrides, const std::string& text = kScene) {
  return load_scene_string(text, overrides, "s.yaml", "/shots/a");
}

using testing::all_errors;

// Exactly one error, attributed to the override (no file position), containing `fragment`.
void expect_override_error(const std::string& assignment, const std::string& fragment) {
  const SceneLoadResult r = load({assignment});
  ASSERT_EQ(r.errors.size(), 1u) << assignment << "\n" << all_errors(r);
  EXPECT_EQ(format_diagnostic(r.errors[0]).rfind("--set " + assignment + ": error: ", 0), 0u)
      << all_errors(r);
  EXPECT_NE(r.errors[0].message.find(fragment), std::string::npos) << all_errors(r);
}

TEST(SceneOverrides, NoOverridesLoadsLikeTheFile) {
  const SceneLoadResult r = load({});
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.timeline.frames.size(), 10u);
}

TEST(SceneOverrides, ReplacesScalarsListsAndMapsByDottedPath) {
  const SceneLoadResult r =
      load({"output.path=/tmp/x.####.exr", "output.depth=float", "coordinates.exterior=clear",
            "timeline.frames=2-4", "canvas.size=[64, 32]", "coordinates.mesh={spacing: 3}"});
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  EXPECT_EQ(s.output.path, "/tmp/x.####.exr");  // absolute paths stay as given
  EXPECT_EQ(s.output.depth, OutputDepth::float32);
  EXPECT_EQ(s.coordinates.exterior, Exterior::clear);
  EXPECT_EQ(s.timeline.frames, (std::vector<int>{2, 3, 4}));
  ASSERT_TRUE(s.canvas.size);
  EXPECT_EQ((*s.canvas.size)[0], 64);
  EXPECT_EQ((*s.canvas.size)[1], 32);
  EXPECT_EQ(s.coordinates.mesh.spacing, 3.0);
}

TEST(SceneOverrides, RelativePathsResolveAgainstTheSceneFolderLikeTheFile) {
  const SceneLoadResult r = load({"output.path=renders/b.####.png"});
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.output.path, "/shots/a/renders/b.####.png");
}

TEST(SceneOverrides, IndexesSequencesWithBracketsOrDots) {
  const SceneLoadResult r = load({"cage[1]=[120, 0]", "timeline.keys.1.frame=8",
                                  "timeline.keys[1].pose.translate=[0, 7]", "cage.3=[0, 90]"});
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  EXPECT_EQ(s.cage[1].x, 120.0);
  EXPECT_EQ(s.cage[3].y, 90.0);
  ASSERT_EQ(s.timeline.keys.size(), 2u);
  EXPECT_EQ(s.timeline.keys[1].frame, 8);
  ASSERT_EQ(s.timeline.keys[1].pose.operations.size(), 1u);
  EXPECT_EQ(s.timeline.keys[1].pose.operations[0].offset.y, 7.0);
}

TEST(SceneOverrides, CreatesMissingMapsAndLaterOverridesWin) {
  const SceneLoadResult r =
      load({"sampling.filter=nearest", "canvas.offset=[3, 4]", "sampling.filter=bilinear"});
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.sampling.filter, Filter::bilinear);
  EXPECT_EQ(r.scene.canvas.offset.x, 3.0);
}

TEST(SceneOverrides, ValuesAreValidatedLikeTheFile) {
  expect_override_error("coordinates.method=greeen", "expected mean-value, harmonic or green");
  expect_override_error("coordinates.methd=green", "unknown key 'methd'");
  expect_override_error("canvas.size=[10]", "canvas.size");
  expect_override_error("cage[0]=5", "expected a point");
  expect_override_error("timeline.keys[1].frame=abc", "timeline.keys[1].frame");
  expect_override_error("output.path=", "output.path");
  expect_override_error("morphox=2", "version 2");
}

TEST(SceneOverrides, CrossFieldChecksSeeTheOverriddenValue) {
  // Keys out of order because of the override: validation reports it at the override.
  const SceneLoadResult r = load({"timeline.keys[1].frame=0"});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all_errors(r).find("--set timeline.keys[1].frame=0: error:"), std::string::npos)
      << all_errors(r);
}

TEST(SceneOverrides, BadPathsAndSyntaxAreReportedByTheOverride) {
  expect_override_error("coordinates.method", "expected KEY=VALUE");
  expect_override_error("=green", "expected KEY=VALUE");
  expect_override_error("timeline.keys[5].frame=3", "has 2 item(s)");
  expect_override_error("cage.x=1", "a sequence");
  expect_override_error("coordinates.method.x=1", "a single value");
  expect_override_error("image[0]=a.png", "not a sequence");
  expect_override_error("coordinates..method=green", "empty key");
  expect_override_error("coordinates.me$thod=green", "expected '.' or '['");
  expect_override_error("$x=green", "unexpected '$'");
  expect_override_error("cage[x]=1", "sequence index");
  expect_override_error("canvas.size=[1, 2", "invalid YAML value");
}

TEST(SceneOverrides, FileErrorsKeepTheirPositions) {
  const SceneLoadResult r = load({"coordinates.exterior=clear"}, kScene + "colour: red\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(r.errors[0].file, "s.yaml");
  EXPECT_EQ(r.errors[0].location.line, 12);
}

// ---------------------------------------------------------------------------------------------
// The engine's parts (scene/scene_overrides.h).
// ---------------------------------------------------------------------------------------------

TEST(SceneOverrides, SplitsKeysIntoSteps) {
  std::vector<OverrideStep> steps;
  ASSERT_EQ(split_override_path("timeline.keys[1].pose", steps), "");
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[0].key, "timeline");
  EXPECT_EQ(steps[1].key, "keys");
  EXPECT_TRUE(steps[2].bracketed);
  EXPECT_EQ(steps[2].index, 1u);
  EXPECT_EQ(steps[3].key, "pose");
  EXPECT_FALSE(steps[3].index);
  // `.N` stays a key until it meets a sequence.
  steps.clear();
  ASSERT_EQ(split_override_path("cage.3", steps), "");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[1].key, "3");
  EXPECT_FALSE(steps[1].index);
  EXPECT_FALSE(steps[1].bracketed);
}

TEST(SceneOverrides, SplitReportsMalformedKeys) {
  auto error = [](const std::string& path) {
    std::vector<OverrideStep> steps;
    return split_override_path(path, steps);
  };
  EXPECT_EQ(error("a..b"), "'a..b' has an empty key");
  EXPECT_EQ(error("a."), "'a.' has an empty key");
  EXPECT_EQ(error(""), "'' has an empty key");
  EXPECT_EQ(error("[0]"), "'[0]' must start with a key");
  EXPECT_EQ(error("cage[x]"), "'cage[x]': '[' must hold a sequence index, e.g. cage[0]");
  EXPECT_EQ(error("cage[]"), "'cage[]': '[' must hold a sequence index, e.g. cage[0]");
  EXPECT_EQ(error("cage[0]x"), "'cage[0]x': expected '.' or '[' after 'cage[0]'");
  EXPECT_EQ(error("a$b"), "'a$b': expected '.' or '[' after 'a'");
  EXPECT_EQ(error("$a"), "'$a': unexpected '$' in the key");
}

TEST(SceneOverrides, LineCountCountsAnUnterminatedLastLine) {
  EXPECT_EQ(line_count(""), 1);
  EXPECT_EQ(line_count("a"), 1);
  EXPECT_EQ(line_count("a\n"), 2);
  EXPECT_EQ(line_count("a\nb"), 2);
}

TEST(SceneOverrides, DiagnosticsOnAnOverridesLinesAreRenamedToIt) {
  std::vector<Diagnostic> d = {{"s.yaml", {3, 1}, "in the file"},
                               {"s.yaml", {20, 4}, "first override"},
                               {"s.yaml", {23, 2}, "second override"},
                               {"s.yaml", {22, 1}, "between"}};
  attribute_to_overrides(d, {{20, 21, "--set a=1"}, {23, 23, "--set b=2"}});
  EXPECT_EQ(d[0].file, "s.yaml");
  EXPECT_EQ(d[0].location.line, 3);
  EXPECT_EQ(d[1].file, "--set a=1");
  EXPECT_EQ(d[1].location.line, 0);
  EXPECT_EQ(d[2].file, "--set b=2");
  EXPECT_EQ(d[2].location.column, 0);
  EXPECT_EQ(d[3].file, "s.yaml");
  EXPECT_EQ(d[3].location.line, 22);
}

TEST(SceneOverrides, MultiLineValuesGetTheirOwnLines) {
  // A value spanning lines is still attributed to its override, and the next override's lines
  // start after it.
  const SceneLoadResult r =
      load({"coordinates.mesh={spacing: 2,\n tolerance: -1}", "sampling.filter=cubic"});
  ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
  EXPECT_EQ(r.errors[0].file, "--set coordinates.mesh={spacing: 2,\n tolerance: -1}");
  EXPECT_EQ(r.errors[1].file, "--set sampling.filter=cubic");
}

}  // namespace
}  // namespace morphox
