// load_scene / load_scene_string (include/morphox/load.h): overrides and the output pattern are
// applied before validation, every problem is a located diagnostic with its field.
#include "morphox/load.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace morphox {
namespace {

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

TEST(ApiLoad, OutputPatternAndOverridesAreValidatedTogether) {
  // A PNG scene asked for half EXRs: valid only once the pattern replaces output.path.
  LoadOptions options;
  options.overrides = {"output.depth=half"};
  EXPECT_THROW(load_scene(kStar, options), SceneError);
  options.output_pattern = "out/f.####.exr";
  const Scene scene = load_scene(kStar, options);
  EXPECT_EQ(scene.output.depth, OutputDepth::half);
  EXPECT_EQ(scene.output.path, std::filesystem::absolute("out/f.####.exr").string());
}

TEST(ApiLoad, TheFilesDepthForItsOwnFormatGivesWayToThePatternsDefault) {
  // Example 01 says `depth: 8` for its PNG frames: an EXR pattern writes half, as before.
  LoadOptions options;
  options.output_pattern = "out/f.####.exr";
  EXPECT_EQ(load_scene(kStar, options).output.depth, OutputDepth::half);
  // An override is the caller's own choice: it must fit.
  options.overrides = {"output.depth=8"};
  EXPECT_THROW(load_scene(kStar, options), SceneError);
}

TEST(ApiLoad, TheOutputPatternWinsOverASetOutputPath) {
  LoadOptions options;
  options.overrides = {"output.path=elsewhere.####.png"};
  options.output_pattern = "/tmp/mine.####.png";
  EXPECT_EQ(load_scene(kStar, options).output.path, "/tmp/mine.####.png");
}

TEST(ApiLoad, AProblemWithTheOutputPatternIsNamedAsThePattern) {
  LoadOptions options;
  options.output_pattern = "/tmp/frames.####.exr";
  options.overrides = {"output.depth=8"};
  try {
    load_scene(kStar, options);
    FAIL() << "8-bit EXR accepted";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, "--set output.depth=8");
    EXPECT_EQ(e.diagnostics()[0].field, "output.depth");
  }
}

TEST(ApiLoad, DiagnosticsCarryFileLineColumnAndField) {
  const std::string text =
      "morphox: 1\nimage: star.png\ncage: [[0, 0], [10, 0], [0, 10]]\n"
      "timeline:\n  fps: -3\n";
  try {
    load_scene_string(text, "shots/a.yaml");
    FAIL() << "negative fps accepted";
  } catch (const SceneError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.file, "shots/a.yaml");
    EXPECT_EQ(d.location.line, 5);
    EXPECT_EQ(d.location.column, 8);
    EXPECT_EQ(d.field, "timeline.fps");
    EXPECT_EQ(std::string(e.what()), format_diagnostic(d));
  }
}

TEST(ApiLoad, RelativePathsResolveAgainstTheOriginsFolder) {
  const Scene scene = load_scene_string(
      "morphox: 1\nimage: star.png\ncage: [[0, 0], [10, 0], [0, 10]]\n", "shots/a.yaml");
  EXPECT_EQ(scene.image, "shots/star.png");
}

TEST(ApiLoad, ATracedCageIsResolvedWhenLoaded) {
  const Scene scene =
      load_scene(std::string(MORPHOX_SOURCE_DIR) + "/examples/07_traced/scene.yaml");
  EXPECT_GE(scene.cage.size(), 3u);
}

}  // namespace
}  // namespace morphox
