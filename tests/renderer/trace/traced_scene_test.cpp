#include "renderer/trace/traced_scene.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/preflight.h"
#include "renderer/render/prepare.h"
#include "scene/layers.h"
#include "scene/scene_io.h"
#include "tests/layered_files.h"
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

// resolve_traced_cage announces its steps and stops with Cancelled in the one whose start sets
// the flag: reading the alpha, or tracing (which would otherwise finish and fill the cage).
TEST(TracedScene, ACancelFlagStopsTheReadOrTheTrace) {
  TempDir dir;
  std::vector<std::string> steps;
  TraceControl control;
  control.on_step = [&](std::string_view step) { steps.emplace_back(step); };
  SceneLoadResult loaded = traced_scene(dir, "{trace: {vertices: 12}}");
  ASSERT_TRUE(loaded.ok());
  ASSERT_TRUE(resolve_traced_cage(loaded.scene, TraceCache{}, control).empty());
  EXPECT_EQ(steps, (std::vector<std::string>{"reading image alpha", "tracing"}));
  for (const char* stop_at : {"reading image alpha", "tracing"}) {
    std::atomic<bool> cancel{false};
    control.cancel = &cancel;
    control.on_step = [&](std::string_view step) {
      if (step == stop_at) cancel = true;
    };
    SceneLoadResult again = traced_scene(dir, "{trace: {vertices: 12}}");
    EXPECT_THROW(resolve_traced_cage(again.scene, TraceCache{}, control), Cancelled) << stop_at;
    EXPECT_TRUE(again.scene.cage.empty());
  }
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

// A PSD of two layers of their own shapes and sizes, and a shot of them (each traced).
std::string write_two_layer_psd(const TempDir& dir) {
  const testing::PsdTestLayer left =
      testing::psd_layer("Left", 2, 3, 30, 30, {250, 20, 20, 255}, {6, 4, 24, 26});
  const testing::PsdTestLayer right =
      testing::psd_layer("Right", 40, 10, 36, 40, {20, 20, 250, 200}, {3, 10, 30, 36});
  const std::string path = dir.file("art.psd");
  std::ofstream(path, std::ios::binary) << testing::psd_file(80, 60, {left, right});
  return path;
}

std::string two_layer_shot(const std::string& left_extra = "    layer: Left\n",
                           const std::string& right_image = "art.psd") {
  return "morphox: 1\n"                                     // 1
         "canvas: {size: [80, 60]}\n"                       // 2
         "layers:\n"                                        // 3
         "  - name: left\n"                                 // 4
         "    image: art.psd\n"                             // 5
         "    cage: {trace: {margin: 2, vertices: 8}}\n" +  // 6
         left_extra +                                       // 7
         "  - name: right\n"                                // 8
         "    image: " +
         right_image +
         "\n"                  // 9
         "    layer: Right\n"  // 10
         "    cage: {trace: {margin: 2, vertices: 8}}\n"
         "output: {path: out/f.#.png}\n";
}

TEST(TracedScene, LayersOfAPsdAreTracedEachFromItsOwnAlpha) {
  TempDir dir;
  const std::string psd = write_two_layer_psd(dir);
  const TraceCache cache{dir.path() / "cache"};
  SceneLoadResult loaded = load_scene_string(two_layer_shot(), "scene.yaml", dir.path().string());
  ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
  Scene& shot = loaded.scene;
  const std::vector<Diagnostic> errors = resolve_traced_cage(shot, cache);
  ASSERT_TRUE(errors.empty()) << format_diagnostic(errors[0]);
  for (std::size_t i = 0; i < 2; ++i) {
    const Layer& layer = shot.layers[i];
    const AlphaPlane alpha = read_source_alpha(psd, "", layer.image_layer);
    EXPECT_EQ(layer.cage, trace_cage(alpha, trace_options_for(*layer.cage_trace)).vertices);
    for (const Vec2 v : layer.cage) {  // in the layer's own pixels
      EXPECT_GE(v.x, -2.0);
      EXPECT_LE(v.x, alpha.width + 2.0);
    }
  }
  EXPECT_NE(shot.layers[0].cage, shot.layers[1].cage);
  // The cache holds one entry per layer (its key is the alpha), and gives the same cages.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache.dir)) {
    entries += e.path().extension() == ".mxt";
  }
  EXPECT_EQ(entries, 2);
  SceneLoadResult again = load_scene_string(two_layer_shot(), "scene.yaml", dir.path().string());
  ASSERT_TRUE(resolve_traced_cage(again.scene, cache).empty());
  EXPECT_EQ(again.scene.layers[1].cage, shot.layers[1].cage);
}

TEST(TracedScene, ALayersSceneReadsAndRendersThatLayer) {
  TempDir dir;
  const std::string psd = write_two_layer_psd(dir);
  SceneLoadResult loaded = load_scene_string(two_layer_shot(), "scene.yaml", dir.path().string());
  ASSERT_TRUE(loaded.ok());
  ASSERT_TRUE(resolve_traced_cage(loaded.scene, TraceCache{}).empty());
  Scene single = layer_scene(loaded.scene, 1);
  ASSERT_EQ(single.image_layer, "Right");
  single.coordinates.exterior = Exterior::clear;
  // Its size from the file's structure, before any pixel is read.
  const Preflight preflight = preflight_scene(single, SourceSize::header, 0);
  ASSERT_FALSE(preflight.problem);
  ASSERT_TRUE(preflight.source);
  EXPECT_EQ(preflight.source->width, 36);
  EXPECT_EQ(preflight.source->height, 40);
  const PreparedScene prepared = prepare_scene(single);
  const Image layer = read_source_image(psd, "", "Right");
  EXPECT_EQ(testing::max_abs_difference(prepared.source, layer), 0.0);
  // The rest pose draws the layer's pixels where its own (0, 0) is: nothing of the other.
  const Image frame = render_frame(prepared, 1.0);
  ASSERT_EQ(frame.width(), 80);
  double worst = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 36; ++x) {
      for (int c = 0; c < 4; ++c) {
        worst = std::max(worst, double(std::abs(frame.at(x, y)[c] - layer.at(x, y)[c])));
      }
    }
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(TracedScene, LayerPicksAreCheckedFromTheFilesStructureAndLocated) {
  TempDir dir;
  write_two_layer_psd(dir);
  write_frame(dir.file("flat.png"), testing::alpha_image(16, 16, testing::blob(8, 8, 5)), {});
  testing::write_ora(dir.file("art.ora"),
                     "<image w='4' h='4'><stack><layer name='x' src='data/x.png'/></stack></image>",
                     {{"data/x.png", testing::slurp(dir.file("flat.png"))}});
  auto errors_of = [&](const std::string& text) {
    SceneLoadResult loaded = load_scene_string(text, "scene.yaml", dir.path().string());
    EXPECT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
    return resolve_traced_cage(loaded.scene, TraceCache{});
  };
  // A name the file does not have, on a layer with an explicit cage (nothing is traced).
  std::string text = two_layer_shot("    layer: Nose\n");
  text.replace(text.find("{trace: {margin: 2, vertices: 8}}"), 33, "[[0, 0], [9, 0], [9, 9]]");
  std::vector<Diagnostic> errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].location.line, 7);
  EXPECT_EQ(errors[0].location.column, 12);
  EXPECT_EQ(errors[0].field, "layers[0].layer");
  EXPECT_EQ(errors[0].message, "layers[0].layer: '" + dir.file("art.psd") +
                                   "' has no layer named 'Nose' (its layers, back to front: "
                                   "'Left', 'Right')");
  // A PSD without `layer:` is its composite; `layer:` on an image without layers is refused
  // at `layer:`.
  errors = errors_of(two_layer_shot("", "flat.png"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "layers[1].layer");
  EXPECT_EQ(errors[0].location.line, 9);
  EXPECT_NE(errors[0].message.find("is not a layered image"), std::string::npos);
  // An OpenRaster file has no single image: without `layer:` it is refused at `image:`.
  text = two_layer_shot("    layer: Left\n", "art.ora");
  text.replace(text.find("    layer: Right\n"), 17, "");
  errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "layers[1].image");
  EXPECT_EQ(errors[0].location.line, 9);
  EXPECT_EQ(errors[0].location.column, 12);
  EXPECT_NE(errors[0].message.find("is an OpenRaster file of layers"), std::string::npos)
      << errors[0].message;
  EXPECT_NE(errors[0].message.find("its layers, back to front: 'x'"), std::string::npos);
}

}  // namespace
}  // namespace morphox
