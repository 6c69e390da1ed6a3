// load_scene / load_scene_string (include/morphox/load.h): overrides and the output pattern are
// applied before validation, every problem is a located diagnostic with its field.
#include "morphox/load.h"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "morphox/image_file.h"
#include "tests/test_support.h"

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

TEST(ApiLoad, LocationsOfFieldsAndTheirNearestRecordedParent) {
  const Scene scene = load_scene_string(
      "morphox: 1\nimage: star.png\ncage: [[0, 0], [10, 0], [0, 10]]\ncoordinates:\n"
      "  method: green\n");
  EXPECT_EQ(location_of(scene, "coordinates.method").line, 5);
  EXPECT_EQ(location_of(scene, "coordinates.method").column, 11);
  EXPECT_EQ(location_of(scene, "coordinates.method.unknown").line, 5);  // its parent's
  EXPECT_EQ(location_of(scene, "timeline.fps").line, 1);                // the document's
  EXPECT_EQ(location_of(Scene{}, "image").line, 0);                     // built in code
}

TEST(ApiLoad, ATracedCageIsResolvedWhenLoaded) {
  const Scene scene =
      load_scene(std::string(MORPHOX_SOURCE_DIR) + "/examples/07_traced/scene.yaml");
  EXPECT_GE(scene.cage.size(), 3u);
}

// A disc of 20 px radius on a 64 × 64 image in `dir`, and a scene tracing 12 vertices on it.
std::filesystem::path traced_scene(const testing::TempDir& dir) {
  Image image(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const float a = (x - 30) * (x - 30) + (y - 34) * (y - 34) < 400 ? 1.0f : 0.0f;
      float* p = image.at(x, y);
      p[0] = p[1] = p[2] = 0.5f * a, p[3] = a;
    }
  }
  write_frame(image, dir.path() / "disc.png");
  const std::filesystem::path scene = dir.path() / "scene.yaml";
  std::ofstream(scene) << "morphox: 1\nimage: disc.png\ncage: {trace: {vertices: 12}}\n";
  return scene;
}

// The trace entries under `folder`.
std::vector<std::filesystem::path> trace_entries(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> entries;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder, ec)) {
    if (e.path().filename().string().starts_with("trace-")) entries.push_back(e.path());
  }
  return entries;
}

void expect_same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)), 0);
}

// Points XDG_CACHE_HOME (the default cache's folder) at `folder` for one scope.
class CacheHome {
 public:
  explicit CacheHome(const std::filesystem::path& folder) {
    if (const char* old = std::getenv("XDG_CACHE_HOME")) old_ = old;
    ::setenv("XDG_CACHE_HOME", folder.c_str(), 1);
  }
  ~CacheHome() {
    old_ ? ::setenv("XDG_CACHE_HOME", old_->c_str(), 1) : ::unsetenv("XDG_CACHE_HOME");
  }

 private:
  std::optional<std::string> old_;
};

TEST(ApiLoad, ATracedCageIsCachedWhereTheOptionsSayAndIsTheSameCage) {
  testing::TempDir dir;
  const std::filesystem::path scene = traced_scene(dir);
  const CacheHome home(dir.path() / "home");

  LoadOptions none;
  none.cache_dir = std::filesystem::path();
  const Scene traced = load_scene(scene, none);
  ASSERT_EQ(traced.cage.size(), 12u);
  EXPECT_TRUE(trace_entries(dir.path()).empty());

  // The default: $XDG_CACHE_HOME/morphox.
  const Scene cold = load_scene(scene);
  ASSERT_EQ(trace_entries(dir.path()).size(), 1u);
  EXPECT_EQ(trace_entries(dir.path())[0].parent_path(), dir.path() / "home" / "morphox");
  const Scene warm = load_scene(scene);
  EXPECT_EQ(trace_entries(dir.path()).size(), 1u);

  // A folder of the caller's (render --cache DIR).
  LoadOptions mine;
  mine.cache_dir = dir.path() / "mine";
  const Scene in_mine = load_scene(scene, mine);
  ASSERT_EQ(trace_entries(dir.path() / "mine").size(), 1u);
  const Scene in_mine_again = load_scene_string(
      "morphox: 1\nimage: disc.png\ncage: {trace: {vertices: 12}}\n", scene.string(), mine);
  EXPECT_EQ(trace_entries(dir.path()).size(), 2u);
  for (const Scene* s : {&cold, &warm, &in_mine, &in_mine_again}) {
    expect_same_bits(s->cage, traced.cage);
  }
}

TEST(ApiLoad, ACacheFolderThatCannotBeWrittenStillLoads) {
  testing::TempDir dir;
  const std::filesystem::path scene = traced_scene(dir);
  std::ofstream(dir.path() / "file") << "not a folder\n";
  LoadOptions options;
  options.cache_dir = dir.path() / "file" / "cache";
  LoadOptions none;
  none.cache_dir = std::filesystem::path();
  expect_same_bits(load_scene(scene, options).cage, load_scene(scene, none).cage);
}

}  // namespace
}  // namespace morphox
