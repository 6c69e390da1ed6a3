// Defaults that depend on other fields (scene/scene_defaults.h), and that the loader fills
// loaded scenes with exactly these.

#include "core/output_format.h"
#include "scene/scene_defaults.h"

#include <gtest/gtest.h>

#include "scene/enum_names.h"
#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;
const std::string& head = testing::square_scene_head;

Scene load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const SceneLoadResult r = load_scene_string(text, overrides, "s.yaml", "/shots");
  EXPECT_TRUE(r.ok()) << all_errors(r);
  return r.scene;
}

std::string first_error(const std::string& text, const std::vector<std::string>& overrides) {
  const SceneLoadResult r = load_scene_string(text, overrides, "s.yaml", "/shots");
  return r.errors.empty() ? "" : r.errors[0].message;
}

Key key_at(int frame) {
  Key k;
  k.frame = frame;
  return k;
}

TEST(SceneDefaults, ExteriorFollowsTheMethod) {
  EXPECT_EQ(default_exterior(CoordinateMethod::mean_value), Exterior::deform);
  EXPECT_EQ(default_exterior(CoordinateMethod::harmonic), Exterior::clear);
  EXPECT_EQ(default_exterior(CoordinateMethod::green), Exterior::clear);
  // A code-built scene's struct default agrees with the default method's.
  const Scene code;
  EXPECT_EQ(code.coordinates.exterior, default_exterior(code.coordinates.method));
}

TEST(SceneDefaults, LoaderUsesTheExteriorDefault) {
  EXPECT_EQ(load(head).coordinates.exterior, default_exterior(CoordinateMethod::mean_value));
  for (const auto& n : coordinate_method_names) {
    EXPECT_EQ(load(head, {"coordinates.method=" + std::string(n.name)}).coordinates.exterior,
              default_exterior(n.value))
        << n.name;
  }
  // Given explicitly, it wins (where the method allows it).
  EXPECT_EQ(load(head, {"coordinates.method=mean-value", "coordinates.exterior=clear"})
                .coordinates.exterior,
            Exterior::clear);
}

TEST(SceneDefaults, FramesRunFromTheFirstKeyToTheLast) {
  EXPECT_EQ(default_frames({}), (std::vector<int>{1}));
  EXPECT_EQ(default_frames({key_at(3)}), (std::vector<int>{3}));
  EXPECT_EQ(default_frames({key_at(2), key_at(4), key_at(6)}), (std::vector<int>{2, 3, 4, 5, 6}));
  EXPECT_EQ(default_frames({key_at(-1), key_at(1)}), (std::vector<int>{-1, 0, 1}));
  // Keys out of order (an error validation reports): the first key's frame alone.
  EXPECT_EQ(default_frames({key_at(9), key_at(4)}), (std::vector<int>{9}));
  EXPECT_EQ(default_frames({key_at(1), key_at(2'000'000)}).size(), 1'000'000u);
}

TEST(SceneDefaults, LoaderUsesTheFrameDefaultOnlyWithoutFrames) {
  const std::string keys =
      "timeline:\n"
      "  keys:\n"
      "    - {frame: 3, pose: rest}\n"
      "    - {frame: 7, pose: rest}\n";
  const Scene s = load(head + keys);
  EXPECT_EQ(s.timeline.frames, default_frames(s.timeline.keys));
  EXPECT_EQ(load(head).timeline.frames, default_frames({}));
  EXPECT_EQ(load(head + keys, {"timeline.frames=5"}).timeline.frames, (std::vector<int>{5}));
}

TEST(SceneDefaults, OutputFormatsAndDepths) {
  EXPECT_EQ(output_extension_list(), ".png, .exr, .tif, .tiff, .jpg or .jpeg");
  EXPECT_EQ(default_depth(".png"), OutputDepth::uint8);
  EXPECT_EQ(default_depth(".exr"), OutputDepth::half);
  EXPECT_EQ(default_depth(".tif"), OutputDepth::uint8);
  EXPECT_EQ(default_depth(".jpeg"), OutputDepth::uint8);
  EXPECT_FALSE(default_depth(".bmp"));
  EXPECT_FALSE(default_depth(".PNG"));  // extensions are compared lower-cased
  EXPECT_EQ(allowed_depths(".png"), "8 or 16");
  EXPECT_EQ(allowed_depths(".exr"), "half or float");
  EXPECT_EQ(allowed_depths(".tif"), "8, 16 or float");
  EXPECT_EQ(allowed_depths(".tiff"), "8, 16 or float");
  EXPECT_EQ(allowed_depths(".jpg"), "8");
  for (const OutputFormat& f : output_formats()) {
    EXPECT_TRUE(depth_allowed(f.extension, f.default_depth)) << f.extension;
    for (OutputDepth d : f.depths) EXPECT_TRUE(depth_allowed(f.extension, d));
  }
  EXPECT_FALSE(depth_allowed(".exr", OutputDepth::uint8));
  EXPECT_FALSE(depth_allowed(".png", OutputDepth::half));
  EXPECT_FALSE(depth_allowed(".jpg", OutputDepth::uint16));
  EXPECT_FALSE(depth_allowed(".bmp", OutputDepth::uint8));
  EXPECT_EQ(output_extension("out/a.####.EXR"), ".exr");
  EXPECT_EQ(output_extension("out.d/frame"), "");
}

TEST(SceneDefaults, DepthForOutputKeepsAllowedDepthsAndFallsBackToTheDefault) {
  EXPECT_EQ(depth_for_output("a.exr", OutputDepth::uint8), OutputDepth::half);
  EXPECT_EQ(depth_for_output("a.exr", OutputDepth::float32), OutputDepth::float32);
  EXPECT_EQ(depth_for_output("a.EXR", OutputDepth::uint16), OutputDepth::half);
  EXPECT_EQ(depth_for_output("a.png", OutputDepth::half), OutputDepth::uint8);
  EXPECT_EQ(depth_for_output("a.png", OutputDepth::uint16), OutputDepth::uint16);
  EXPECT_EQ(depth_for_output("a.tif", OutputDepth::float32), OutputDepth::float32);
  EXPECT_EQ(depth_for_output("a.jpg", OutputDepth::uint16), OutputDepth::uint8);
  EXPECT_EQ(depth_for_output("a.bmp", OutputDepth::half), OutputDepth::half);
}

TEST(SceneDefaults, LoaderUsesTheOutputRules) {
  for (const OutputFormat& f : output_formats()) {
    const std::string path = "output.path=a.####" + std::string(f.extension);
    EXPECT_EQ(load(head, {path}).output.depth, f.default_depth) << f.extension;
    for (const auto& n : depth_names) {
      const std::vector<std::string> overrides = {path, "output.depth=" + std::string(n.name)};
      if (depth_allowed(f.extension, n.value)) {
        EXPECT_EQ(load(head, overrides).output.depth, n.value);
      } else {
        EXPECT_EQ(first_error(head, overrides),
                  "output.depth: " + std::string(n.name) + " is not valid for " +
                      std::string(f.extension) + " (expected " + allowed_depths(f.extension) + ")");
      }
    }
  }
  EXPECT_EQ(first_error(head, {"output.path=a.bmp"}),
            "output.path: unsupported image format '.bmp' (expected .png, .exr, .tif, .tiff, "
            ".jpg or .jpeg)");
  EXPECT_EQ(load(head, {"output.path=a.####.PNG"}).output.depth, OutputDepth::uint8);
}

}  // namespace
}  // namespace morphox
