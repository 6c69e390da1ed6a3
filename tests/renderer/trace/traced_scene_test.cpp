#include "renderer/trace/traced_scene.h"

#include <gtest/gtest.h>

#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "scene/scene_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

// A blob image in `dir` and a scene on it whose cage is `cage_text`.
SceneLoadResult traced_scene(const TempDir& dir, const std::string& cage_text,
                             const std::string& keys = "[{frame: 1, pose: rest}]",
                             const Image& image = testing::alpha_image(72, 64,
                                                                       testing::blob(36, 32, 18))) {
  write_frame(dir.file("shape.png"), image, {.depth = OutputDepth::uint8, .fps = {24, 1}});
  const std::string text = "morphox: 1\nimage: shape.png\ncage: " + cage_text +
                           "\ncoordinates: {exterior: clear}\n"
                           "timeline: {keys: " +
                           keys + "}\noutput: {path: out/f.#.png}\n";
  return load_scene_string(text, "scene.yaml", dir.path().string());
}

TEST(TracedScene, LoadsTheOptionsAndTracesOnResolve) {
  TempDir dir;
  SceneLoadResult loaded = traced_scene(dir, "{trace: {margin: 3, tolerance: 0.5}}");
  ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
  Scene& scene = loaded.scene;
  ASSERT_TRUE(scene.cage_trace);
  EXPECT_EQ(scene.cage_trace->margin, 3.0);
  EXPECT_EQ(scene.cage_trace->tolerance, 0.5);
  EXPECT_TRUE(scene.cage.empty());
  const std::vector<Diagnostic> errors = resolve_traced_cage(scene);
  ASSERT_TRUE(errors.empty()) << format_diagnostic(errors[0]);
  const Image source = read_source_image(scene.image);
  const TracedCage direct = trace_cage(source, trace_options_for(*scene.cage_trace));
  EXPECT_EQ(scene.cage, direct.vertices);
  testing::expect_cage_bounds(scene.cage, source, kVisibleAlpha, 3.0, 4.5);
}

TEST(TracedScene, ExplicitCagesAreUntouched) {
  TempDir dir;
  SceneLoadResult loaded = traced_scene(dir, "[[1, 1], [60, 2], [30, 50]]");
  ASSERT_TRUE(loaded.ok());
  EXPECT_FALSE(loaded.scene.cage_trace);
  EXPECT_TRUE(resolve_traced_cage(loaded.scene).empty());
  EXPECT_EQ(loaded.scene.cage.size(), 3u);
}

TEST(TracedScene, ExplicitPosesMustMatchTheVertexCount) {
  TempDir dir;
  const std::string pose =
      "[{frame: 1, pose: rest}, {frame: 5, pose: [[0, 0], [9, 0], [9, 5], [9, 9], [5, 9], "
      "[0, 9], [0, 5], [0, 2]]}]";
  SceneLoadResult unfixed = traced_scene(dir, "{trace: {}}", pose);
  ASSERT_EQ(unfixed.errors.size(), 1u);
  EXPECT_NE(unfixed.errors[0].message.find("set cage.trace.vertices: 8"), std::string::npos)
      << unfixed.errors[0].message;
  SceneLoadResult wrong = traced_scene(dir, "{trace: {vertices: 4}}", pose);
  ASSERT_EQ(wrong.errors.size(), 1u);
  EXPECT_NE(wrong.errors[0].message.find("cage.trace.vertices is 4"), std::string::npos);
  SceneLoadResult right = traced_scene(dir, "{trace: {vertices: 8}}", pose);
  ASSERT_TRUE(right.ok());
  ASSERT_TRUE(resolve_traced_cage(right.scene).empty());
  EXPECT_EQ(right.scene.cage.size(), 8u);
}

TEST(TracedScene, ReferencesAreCheckedAgainstTheTracedCage) {
  TempDir dir;
  SceneLoadResult loaded =
      traced_scene(dir, "{trace: {vertices: 8}}",
                   "[{frame: 1, pose: rest}, {frame: 5, pose: {move: {9: [1, 1]}}}]");
  ASSERT_TRUE(loaded.ok());
  const std::vector<Diagnostic> errors = resolve_traced_cage(loaded.scene);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("vertex 9 does not exist"), std::string::npos);
}

TEST(TracedScene, BadOptionsAndTransparentImagesPointAtTheTrace) {
  TempDir dir;
  SceneLoadResult bad = traced_scene(dir, "{trace: {margin: -2}}");
  ASSERT_TRUE(bad.ok());
  std::vector<Diagnostic> errors = resolve_traced_cage(bad.scene);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].location.line, 3);
  EXPECT_NE(errors[0].message.find("cage.trace.margin:"), std::string::npos);

  SceneLoadResult clear = traced_scene(dir, "{trace: {}}", "[{frame: 1, pose: rest}]", Image(8, 8));
  ASSERT_TRUE(clear.ok());
  errors = resolve_traced_cage(clear.scene);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].location.line, 3);
  EXPECT_NE(errors[0].message.find("fully transparent"), std::string::npos);

  SceneLoadResult typo = traced_scene(dir, "{trace: {margn: 2}}");
  ASSERT_EQ(typo.errors.size(), 1u);
  SceneLoadResult no_trace = traced_scene(dir, "{outline: 2}");
  EXPECT_FALSE(no_trace.ok());
}

TEST(TracedScene, RestPoseRenderReproducesTheSourceExactly) {
  TempDir dir;
  // The default (adaptive) and the interpolating filters reproduce the source at the rest pose;
  // EWA blurs by design.
  for (const std::string filter : {"adaptive", "bilinear", "nearest"}) {
    SCOPED_TRACE(filter);
    SceneLoadResult loaded = traced_scene(dir, "{trace: {}}");
    ASSERT_TRUE(loaded.ok());
    Scene& scene = loaded.scene;
    scene.sampling.filter = filter == "nearest"    ? Filter::nearest
                            : filter == "bilinear" ? Filter::bilinear
                                                   : Filter::adaptive;
    ASSERT_TRUE(resolve_traced_cage(scene).empty());
    const PreparedScene prepared = prepare_scene(scene);
    const Image frame = render_frame(prepared, 1.0);
    ASSERT_EQ(frame.width(), prepared.source.width());
    EXPECT_LE(testing::max_abs_difference(frame, prepared.source), 1e-6);
  }
}

}  // namespace
}  // namespace morphox
