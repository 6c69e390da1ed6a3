// `layers:` and `order:` (docs/scene-format.md "Layers"): every field of a layer read back,
// the default frame range over every key of the shot, the top-level fields a layered scene
// refuses, names, parents and order keys checked, each error at its line and column, and
// `--set` reaching layer fields.

#include "scene/read_sections.h"

#include <gtest/gtest.h>

#include "morphox/load.h"
#include "scene/layers.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;
using testing::expect_one_error;
using testing::load_test_scene;

const std::string shot =
    "morphox: 1\n"                                                                 // 1
    "canvas: {size: [1920, 1080], background: [0, 0, 0, 1]}\n"                     // 2
    "timeline: {fps: 24, interpolation: catmull-rom}\n"                            // 3
    "layers:\n"                                                                    // 4
    "  - name: plate\n"                                                            // 5
    "    image: plate.exr\n"                                                       // 6
    "  - name: body\n"                                                             // 7
    "    image: body.png\n"                                                        // 8
    "    image_colorspace: sRGB\n"                                                 // 9
    "    offset: [700, 240]\n"                                                     // 10
    "    cage: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"                         // 11
    "    groups: {top: [0, 1]}\n"                                                  // 12
    "    coordinates: {method: green}\n"                                           // 13
    "    sampling: {filter: bilinear, feather: 2}\n"                               // 14
    "    keys:\n"                                                                  // 15
    "      - {frame: 1, pose: rest}\n"                                             // 16
    "      - {frame: 48, pose: {translate: {by: [0, -4], group: top}}}\n"          // 17
    "    opacity: [{frame: 1, value: 1}, {frame: 90, value: 0, ease: ease-in}]\n"  // 18
    "  - name: arm\n"                                                              // 19
    "    image: /abs/arm.png\n"                                                    // 20
    "    offset: [{frame: 5, value: [900, 400], ease: ease-out}, {frame: 20, value: [910, 380]}]\n"
    "    cage: {trace: {margin: 4, vertices: 24}}\n"                       // 22
    "    parent: body\n"                                                   // 23
    "    visible: [{frame: 1, value: true}, {frame: 60, value: false}]\n"  // 24
    "order:\n"                                                             // 25
    "  - {frame: 1, layers: [plate, arm, body]}\n"                         // 26
    "  - {frame: 40, layers: [plate, body, arm]}\n"                        // 27
    "output:\n"                                                            // 28
    "  path: out/shot.####.exr\n";                                         // 29

TEST(ReadLayers, ASingleImageSceneHasNone) {
  SceneLoadResult r = load_scene_file(MORPHOX_SOURCE_DIR "/examples/04_spin/arap.yaml");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_TRUE(r.scene.layers.empty());
  EXPECT_TRUE(r.scene.order.empty());
  EXPECT_FALSE(r.scene.canvas.fit);
  EXPECT_EQ(r.scene.canvas.margin, 0.0);
}

TEST(ReadLayers, EveryFieldReadBack) {
  SceneLoadResult r = load_test_scene(shot);
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  // The top level keeps no image part of its own.
  EXPECT_TRUE(s.image.empty());
  EXPECT_TRUE(s.cage.empty());
  EXPECT_FALSE(s.cage_trace);
  EXPECT_TRUE(s.timeline.keys.empty());
  EXPECT_EQ(s.timeline.interpolation, Interpolation::catmull_rom);
  EXPECT_EQ((*s.canvas.size)[0], 1920);
  EXPECT_EQ(s.canvas.background[3], 1.0f);
  ASSERT_EQ(s.layers.size(), 3u);

  const Layer& plate = s.layers[0];
  EXPECT_EQ(plate.name, "plate");
  EXPECT_EQ(plate.image, "/shots/a/plate.exr");  // relative to the scene's folder
  EXPECT_EQ(plate.image_location.line, 6);
  EXPECT_EQ(plate.image_location.column, 12);
  EXPECT_FALSE(plate.has_cage());
  EXPECT_EQ(plate.offset.value, (Vec2{0, 0}));
  EXPECT_TRUE(plate.offset.keys.empty());
  EXPECT_EQ(plate.opacity.value, 1.0);
  EXPECT_TRUE(plate.visible.value);
  EXPECT_EQ(plate.parent, "");
  EXPECT_EQ(plate.location.line, 5);
  EXPECT_EQ(plate.location.column, 5);

  const Layer& body = s.layers[1];
  EXPECT_EQ(body.image_colorspace, "sRGB");
  EXPECT_EQ(body.offset.value, (Vec2{700, 240}));
  ASSERT_EQ(body.cage.size(), 4u);
  EXPECT_EQ(body.cage[2], (Vec2{100, 100}));
  EXPECT_EQ(body.cage_location.line, 11);
  EXPECT_EQ(body.groups.at("top"), (std::vector<int>{0, 1}));
  EXPECT_EQ(body.coordinates.method, CoordinateMethod::green);
  EXPECT_EQ(body.coordinates.exterior, Exterior::clear);  // green's default
  EXPECT_EQ(body.sampling.filter, Filter::bilinear);
  EXPECT_EQ(body.sampling.feather, 2.0);
  ASSERT_EQ(body.keys.size(), 2u);
  EXPECT_EQ(body.keys[1].frame, 48);
  ASSERT_EQ(body.keys[1].pose.operations.size(), 1u);
  EXPECT_EQ(body.keys[1].pose.operations[0].group, "top");
  EXPECT_EQ(body.keys[1].pose.operations[0].offset, (Vec2{0, -4}));
  ASSERT_EQ(body.opacity.keys.size(), 2u);
  EXPECT_EQ(body.opacity.keys[1].frame, 90);
  EXPECT_EQ(body.opacity.keys[1].value, 0.0);
  EXPECT_EQ(body.opacity.keys[1].ease.bezier[0], 0.42);
  EXPECT_TRUE(body.opacity.keys[0].ease.is_linear());
  EXPECT_EQ(body.opacity.keys[1].location.line, 18);
  EXPECT_EQ(body.opacity.keys[1].location.column, 37);

  const Layer& arm = s.layers[2];
  EXPECT_EQ(arm.image, "/abs/arm.png");
  ASSERT_EQ(arm.offset.keys.size(), 2u);
  EXPECT_EQ(arm.offset.keys[0].frame, 5);
  EXPECT_EQ(arm.offset.keys[0].value, (Vec2{900, 400}));
  EXPECT_EQ(arm.offset.keys[0].ease.bezier[2], 0.58);
  EXPECT_EQ(arm.offset.keys[1].value, (Vec2{910, 380}));
  ASSERT_TRUE(arm.cage_trace);
  EXPECT_EQ(arm.cage_trace->margin, 4.0);
  EXPECT_EQ(arm.cage_trace->vertices, 24);
  EXPECT_TRUE(arm.cage.empty());  // traced when the scene is used (load_scene)
  EXPECT_TRUE(arm.has_cage());
  EXPECT_EQ(arm.parent, "body");
  ASSERT_EQ(arm.visible.keys.size(), 2u);
  EXPECT_TRUE(arm.visible.keys[0].value);
  EXPECT_FALSE(arm.visible.keys[1].value);
  EXPECT_EQ(arm.visible.keys[1].frame, 60);

  ASSERT_EQ(s.order.size(), 2u);
  EXPECT_EQ(s.order[0].frame, 1);
  EXPECT_EQ(s.order[0].layers, (std::vector<std::string>{"plate", "arm", "body"}));
  EXPECT_EQ(s.order[1].frame, 40);
  EXPECT_EQ(s.order[1].location.line, 27);
  EXPECT_EQ(s.output.path, "/shots/a/out/shot.####.exr");

  // Fields are located by their path in the file.
  EXPECT_EQ(location_of(s, "layers[1].coordinates.method").line, 13);
  EXPECT_EQ(location_of(s, "layers[2].cage.trace.vertices").line, 22);
  EXPECT_EQ(location_of(s, "layers[2].offset[1].value").column, 80);
}

TEST(ReadLayers, DefaultFramesSpanEveryKeyOfTheShot) {
  // Pose keys 1..48, opacity keys to 90, offset 5..20, visible to 60, order to 40.
  SceneLoadResult r = load_test_scene(shot);
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.timeline.frames.size(), 90u);
  EXPECT_EQ(r.scene.timeline.frames.front(), 1);
  EXPECT_EQ(r.scene.timeline.frames.back(), 90);

  const std::string head = "morphox: 1\ncanvas: {size: [8, 8]}\nlayers:\n";
  auto frames = [&](const std::string& layers, const std::string& rest = "") {
    SceneLoadResult loaded = load_test_scene(head + layers + rest);
    EXPECT_TRUE(loaded.ok()) << all_errors(loaded);
    const std::vector<int>& f = loaded.scene.timeline.frames;
    return f.empty() ? std::pair(0, 0) : std::pair(f.front(), f.back());
  };
  EXPECT_EQ(frames("  - {name: a, image: a.png}\n"), std::pair(1, 1));
  EXPECT_EQ(frames("  - {name: a, image: a.png, visible: [{frame: -3, value: true}]}\n"
                   "  - {name: b, image: b.png, offset: [{frame: 7, value: [0, 0]}]}\n"),
            std::pair(-3, 7));
  EXPECT_EQ(frames("  - {name: a, image: a.png}\n  - {name: b, image: b.png}\n",
                   "order: [{frame: 12, layers: [b, a]}, {frame: 30, layers: [a, b]}]\n"),
            std::pair(12, 30));
  // timeline.frames still wins.
  EXPECT_EQ(frames("  - {name: a, image: a.png, opacity: [{frame: 1, value: 0}, {frame: 9, "
                   "value: 1}]}\n",
                   "timeline: {frames: 3-4}\n"),
            std::pair(3, 4));
}

// A two-layer shot: `a` without a cage, `b` with a triangle. `extra` goes after line 8 (b's
// cage), `top` after line 1.
std::string small(const std::string& extra = "", const std::string& top = "") {
  return "morphox: 1\n" + top +
         "canvas: {size: [64, 64]}\n"
         "layers:\n"
         "  - name: a\n"
         "    image: a.png\n"
         "  - name: b\n"
         "    image: b.png\n"
         "    cage: [[0, 0], [10, 0], [10, 10]]\n" +
         extra;
}

TEST(ReadLayers, TheSmallShotLoads) {
  SceneLoadResult r = load_test_scene(small());
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.layers.size(), 2u);
}

TEST(ReadLayers, ALayerOfALayeredImage) {
  SceneLoadResult r = load_test_scene(small("    layer: \"Body copy\"\n"));
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Layer& b = r.scene.layers[1];
  EXPECT_EQ(b.image_layer, "Body copy");
  EXPECT_EQ(location_of(r.scene, "layers[1].layer").line, 9);
  EXPECT_EQ(location_of(r.scene, "layers[1].layer").column, 12);
  EXPECT_TRUE(r.scene.layers[0].image_layer.empty());
  // Carried to the layer's single-image scene, found there at its own place.
  const Scene single = layer_scene(r.scene, 1);
  EXPECT_EQ(single.image_layer, "Body copy");
  EXPECT_EQ(location_of(single, "layer").line, 9);
  EXPECT_TRUE(layer_scene(r.scene, 0).image_layer.empty());
  // The file is not read here: whether it has that layer is checked when the scene is
  // loaded with its images (renderer/trace/traced_scene.h).
  expect_one_error(small("    layer: \"\"\n"), 9, 12, "layers[1].layer: must not be empty");
  expect_one_error(small("    layer: [a]\n"), 9, 12, "layers[1].layer: expected text");
  // A single-image scene has no such key: its image is one picture.
  expect_one_error(testing::square_scene_head + "layer: a\n", 4, 1, "unknown key 'layer'");
}

TEST(ReadLayers, SingleImageFieldsAreErrorsAtTheirKey) {
  SceneLoadResult r = load_test_scene(
      "morphox: 1\n"
      "image: x.png\n"
      "image_colorspace: sRGB\n"
      "cage: [[0, 0], [1, 0], [1, 1]]\n"
      "groups: {g: [0]}\n"
      "coordinates: {method: green}\n"
      "sampling: {filter: ewa}\n"
      "timeline: {fps: 24, keys: [{frame: 1, pose: rest}]}\n"
      "canvas: {size: [8, 8], offset: [1, 2]}\n"
      "layers: [{name: a, image: a.png}]\n");
  ASSERT_EQ(r.errors.size(), 8u) << all_errors(r);
  const std::vector<std::pair<int, int>> at{{2, 1}, {3, 1}, {4, 1},  {5, 1},
                                            {6, 1}, {7, 1}, {8, 21}, {9, 24}};
  const std::vector<std::string> field{"image",         "image_colorspace", "cage",
                                       "groups",        "coordinates",      "sampling",
                                       "timeline.keys", "canvas.offset"};
  for (std::size_t i = 0; i < at.size(); ++i) {
    EXPECT_EQ(r.errors[i].location.line, at[i].first) << all_errors(r);
    EXPECT_EQ(r.errors[i].location.column, at[i].second) << all_errors(r);
    EXPECT_EQ(r.errors[i].message.rfind(field[i] + ": belongs to each layer", 0), 0u)
        << all_errors(r);
  }
}

TEST(ReadLayers, ShapeErrorsLocated) {
  expect_one_error("morphox: 1\ncanvas: {size: [8, 8]}\nlayers: []\n", 3, 9,
                   "layers: must list at least one layer");
  expect_one_error("morphox: 1\ncanvas: {size: [8, 8]}\nlayers: {a: 1}\n", 3, 9,
                   "layers: expected a list");
  expect_one_error("morphox: 1\nlayers: [{name: a, image: a.png}]\n", 1, 1, "needs canvas.size");
  expect_one_error(testing::square_scene_head + "order: []\n", 4, 1,
                   "order: is the draw order of layers");
  expect_one_error(small("    colour: red\n"), 9, 5, "unknown key 'colour' in layers[1]");
  expect_one_error(small("", "").replace(small().find("    image: b.png\n"), 17, ""), 6, 5,
                   "missing required key 'image' in layers[1]");
  expect_one_error(small("    parent: \"\"\n"), 9, 13, "layers[1].parent: must not be empty");
}

TEST(ReadLayers, NameErrorsLocated) {
  auto renamed = [](const std::string& name) {
    std::string text = small();
    text.replace(text.find("name: b"), 7, "name: " + name);
    return text;
  };
  expect_one_error(renamed("a"), 6, 11, "layers[1].name: 'a' is already the name of layers[0]");
  expect_one_error(renamed("2b"), 6, 11, "layers[1].name: '2b' is not a name");
  expect_one_error(renamed("rgba"), 6, 11, "'rgba' is reserved");
  expect_one_error(renamed("CryptoMatte"), 6, 11, "'CryptoMatte' is reserved");
  expect_one_error(renamed("\"left arm\""), 6, 11, "is not a name");
}

TEST(ReadLayers, ParentErrorsLocated) {
  expect_one_error(small("    parent: c\n"), 9, 13, "layers[1].parent: no layer is named 'c'");
  expect_one_error(small("    parent: b\n"), 9, 13,
                   "layers[1].parent: parents form a cycle (b → b)");
  std::string cycle = small("    parent: a\n");
  cycle.replace(cycle.find("    image: a.png\n"), 17, "    image: a.png\n    parent: b\n");
  SceneLoadResult r = load_test_scene(cycle);
  ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
  EXPECT_EQ(r.errors[0].location.line, 6);
  EXPECT_EQ(r.errors[0].location.column, 13);
  EXPECT_EQ(r.errors[0].message, "layers[0].parent: parents form a cycle (a → b → a)");
  EXPECT_EQ(r.errors[1].location.line, 10);
  EXPECT_EQ(r.errors[1].field, "layers[1].parent");
  // A chain is fine.
  std::string chain = small("    parent: a\n");
  EXPECT_TRUE(load_test_scene(chain).ok()) << all_errors(load_test_scene(chain));
}

TEST(ReadLayers, OrderErrorsLocated) {
  expect_one_error(small("order: [{frame: 1, layers: [a]}]\n"), 9, 28,
                   "order[0].layers: every layer must be listed once, but b is missing");
  expect_one_error(small("order: [{frame: 1, layers: [a, b, a]}]\n"), 9, 35,
                   "order[0].layers: layer 'a' is listed twice");
  expect_one_error(small("order: [{frame: 1, layers: [a, b, c]}]\n"), 9, 35,
                   "order[0].layers: no layer is named 'c'");
  expect_one_error(
      small("order: [{frame: 5, layers: [a, b]}, {frame: 5, layers: [b, a]}]\n"), 9, 45,
      "order[1].frame: key frames must increase strictly, but frame 5 follows frame 5");
  expect_one_error(small("order: [{frame: 1, layers: [a, [b]]}]\n"), 9, 32,
                   "order[0].layers[1]: expected a layer name");
  expect_one_error(small("order: [{layers: [a, b]}]\n"), 9, 9, "missing required key 'frame'");
  EXPECT_TRUE(load_test_scene(small("order: [{frame: 1, layers: [b, a]}]\n")).ok());
}

TEST(ReadLayers, KeyedValueErrorsLocated) {
  expect_one_error(small("    opacity: 1.5\n"), 9, 14, "layers[1].opacity: must lie in [0, 1]");
  expect_one_error(small("    opacity: [{frame: 1, value: 0}, {frame: 1, value: 1}]\n"), 9, 45,
                   "layers[1].opacity[1].frame: key frames must increase strictly");
  expect_one_error(small("    opacity: [{frame: 1, value: -0.5}]\n"), 9, 33,
                   "layers[1].opacity[0].value: must lie in [0, 1]");
  expect_one_error(small("    opacity: [{frame: 1}]\n"), 9, 15,
                   "missing required key 'value' in layers[1].opacity[0]");
  expect_one_error(small("    visible: maybe\n"), 9, 14,
                   "layers[1].visible: expected true or false");
  expect_one_error(small("    visible: [{frame: 1, value: true, ease: linear}]\n"), 9, 39,
                   "unknown key 'ease' in layers[1].visible[0]");
  expect_one_error(small("    offset: [1]\n"), 9, 13, "layers[1].offset: expected a point");
  expect_one_error(small("    offset: [{frame: 1, value: [0, 0], ease: bouncy}]\n"), 9, 46,
                   "layers[1].offset[0].ease: expected");
  expect_one_error(small("    offset: [{frame: x, value: [0, 0]}]\n"), 9, 22,
                   "layers[1].offset[0].frame: expected a whole number");
  expect_one_error(small("    offset: [{frame: 1, value: [0, 1e9]}]\n"), 9, 36, "out of range");
}

TEST(ReadLayers, CagePartErrorsLocated) {
  std::string text = small();
  text.replace(text.find("    image: a.png\n"), 17, "    image: a.png\n    keys: []\n");
  expect_one_error(text, 6, 5, "layers[0].keys: the layer has no cage");
  text = small();
  text.replace(text.find("    image: a.png\n"), 17, "    image: a.png\n    groups: {}\n");
  expect_one_error(text, 6, 5, "layers[0].groups: the layer has no cage");

  std::string flat = small();
  flat.replace(flat.find("[10, 10]]"), 9, "[20, 0]]");
  expect_one_error(flat, 8, 11, "layers[1].cage: is not a simple polygon");
  expect_one_error(small("    keys: [{frame: 2, pose: rest}, {frame: 1, pose: rest}]\n"), 9, 44,
                   "layers[1].keys[1].frame: key frames must increase strictly");
  expect_one_error(small("    keys: [{frame: 1, pose: {translate: {by: [1, 1], group: g}}}]\n"), 9,
                   61, "group 'g' is not defined in 'layers[1].groups'");
  expect_one_error(small("    groups: {g: [7]}\n"), 9, 18,
                   "layers[1].groups.g: vertex 7 does not exist");
  expect_one_error(small("    coordinates: {method: harmonic, exterior: deform}\n"), 9, 47,
                   "layers[1].coordinates.exterior: 'deform' is not available for harmonic");
  expect_one_error(small("    keys: [{frame: 1, pose: [[0, 0], [1, 0]]}]\n"), 9, 29,
                   "layers[1].keys[0].pose: has 2 vertices, but the cage has 3");
  expect_one_error(small("    keys: [{frame: 1, pose: {scale: {by: 1000000}}}]\n"), 9, 29,
                   "layers[1].keys[0].pose: moves cage vertex");
  std::string traced = small();
  traced.replace(traced.find("[[0, 0], [10, 0], [10, 10]]"), 27, "{trace: {}}");
  expect_one_error(traced + "    keys: [{frame: 1, pose: [[0, 0], [1, 0], [1, 1]]}]\n", 9, 29,
                   "set layers[1].cage.trace.vertices: 3");
}

TEST(ReadLayers, CanvasFit) {
  SceneLoadResult r =
      load_test_scene(testing::square_scene_head + "canvas: {size: fit, margin: 8}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_TRUE(r.scene.canvas.fit);
  EXPECT_EQ(r.scene.canvas.margin, 8.0);
  EXPECT_FALSE(r.scene.canvas.size);
  r = load_test_scene(testing::square_scene_head + "canvas: {size: fit}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.canvas.margin, 0.0);
  // A layered shot may fit its canvas instead of giving the size.
  std::string fit = small();
  fit.replace(fit.find("[64, 64]"), 8, "fit");
  EXPECT_TRUE(load_test_scene(fit).ok()) << all_errors(load_test_scene(fit));

  const std::string& head = testing::square_scene_head;
  expect_one_error(head + "canvas: {size: [10, 10], margin: 2}\n", 4, 34,
                   "canvas.margin: only with size: fit");
  expect_one_error(head + "canvas: {margin: 2}\n", 4, 18, "canvas.margin: only with size: fit");
  expect_one_error(head + "canvas: {size: fit, margin: -1}\n", 4, 29,
                   "canvas.margin: must be from 0 to");
  expect_one_error(head + "canvas: {size: fits}\n", 4, 16, "expected [width, height] or fit");
}

TEST(ReadLayers, OverridesReachLayerFields) {
  SceneLoadResult r = load_scene_string(
      small(), {"layers[1].opacity=0.5", "layers.0.offset=[3, 4]", "layers[1].parent=a"}, "s.yaml",
      "/shots/a");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.layers[1].opacity.value, 0.5);
  EXPECT_EQ(r.scene.layers[0].offset.value, (Vec2{3, 4}));
  EXPECT_EQ(r.scene.layers[1].parent, "a");
  r = load_scene_string(small(), {"layers[1].opacity=2"}, "s.yaml", "/shots/a");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(r.errors[0].file, "--set layers[1].opacity=2");
  EXPECT_NE(r.errors[0].message.find("layers[1].opacity: must lie in [0, 1]"), std::string::npos);
  r = load_scene_string(small(), {"layers[2].opacity=1"}, "s.yaml", "/shots/a");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_NE(r.errors[0].message.find("has 2 item(s)"), std::string::npos) << all_errors(r);
}

}  // namespace
}  // namespace morphox
