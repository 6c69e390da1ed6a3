// Layers' keyed values at a frame (linear with CSS easing, held outside the keys; visible
// stepped), the draw order at a frame, layer names and a layer as a single-image scene.

#include "scene/layers.h"

#include <gtest/gtest.h>

#include "morphox/load.h"
#include "scene/easing.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

Keyed<double> ramp(Easing ease = {}) {
  return {0.0, {{10, 0.0, ease, {}}, {20, 1.0, {}, {}}, {30, 0.5, {}, {}}}};
}

TEST(KeyedValue, ConstantWithoutKeys) {
  EXPECT_EQ(value_at(Keyed<double>{0.25, {}}, -100.0), 0.25);
  EXPECT_EQ(value_at(Keyed<Vec2>{{3, 4}, {}}, 7.5), (Vec2{3, 4}));
  EXPECT_FALSE(value_at(Keyed<bool>{false, {}}, 1.0));
}

TEST(KeyedValue, LinearBetweenKeysHeldOutside) {
  const Keyed<double> v = ramp();
  EXPECT_EQ(value_at(v, 0.0), 0.0);  // before the first key: the first value
  EXPECT_EQ(value_at(v, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(value_at(v, 12.5), 0.25);
  EXPECT_EQ(value_at(v, 20.0), 1.0);  // at a key: its value exactly
  EXPECT_DOUBLE_EQ(value_at(v, 25.0), 0.75);
  EXPECT_EQ(value_at(v, 30.0), 0.5);
  EXPECT_EQ(value_at(v, 99.0), 0.5);  // after the last key: the last value
}

TEST(KeyedValue, SegmentEasedByItsFirstKey) {
  const Easing ease_in = *easing_from_keyword("ease-in");
  const Keyed<double> v = ramp(ease_in);
  EXPECT_DOUBLE_EQ(value_at(v, 14.0), apply_easing(ease_in, 0.4));
  EXPECT_LT(value_at(v, 14.0), 0.4);
  // The next segment is key 1's, which is linear.
  EXPECT_DOUBLE_EQ(value_at(v, 25.0), 0.75);
}

TEST(KeyedValue, PointsMoveOnStraightLines) {
  const Keyed<Vec2> offset{{}, {{0, {0, 10}, {}, {}}, {4, {100, -10}, {}, {}}}};
  const Vec2 p = value_at(offset, 1.0);
  EXPECT_DOUBLE_EQ(p.x, 25.0);
  EXPECT_DOUBLE_EQ(p.y, 5.0);
}

TEST(KeyedValue, VisibleIsStepped) {
  const Keyed<bool> v{true, {{5, false, {}, {}}, {10, true, {}, {}}}};
  EXPECT_FALSE(value_at(v, 1.0));  // the first key's value before it
  EXPECT_FALSE(value_at(v, 9.99));
  EXPECT_TRUE(value_at(v, 10.0));
  EXPECT_TRUE(value_at(v, 50.0));
}

TEST(KeyedValue, OpacityIsClampedWhenAnEaseOvershoots) {
  Layer layer;
  layer.opacity = {1.0, {{0, 0.0, Easing{{0.5, 2.0, 0.5, 2.0}}, {}}, {10, 1.0, {}, {}}}};
  EXPECT_GT(value_at(layer.opacity, 5.0), 1.0);
  EXPECT_EQ(opacity_at(layer, 5.0), 1.0);
}

Scene three_layers() {
  Scene scene;
  for (const char* name : {"plate", "body", "arm"}) {
    Layer layer;
    layer.name = name;
    scene.layers.push_back(layer);
  }
  return scene;
}

TEST(LayerOrder, ListOrderWithoutKeys) {
  EXPECT_EQ(layer_order_at(three_layers(), 5.0), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(LayerOrder, SteppedKeys) {
  Scene scene = three_layers();
  scene.order = {{10, {"plate", "arm", "body"}, {}}, {40, {"arm", "plate", "body"}, {}}};
  EXPECT_EQ(layer_order_at(scene, 1.0), (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ(layer_order_at(scene, 39.5), (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ(layer_order_at(scene, 40.0), (std::vector<std::size_t>{2, 0, 1}));
  EXPECT_EQ(layer_order_at(scene, 400.0), (std::vector<std::size_t>{2, 0, 1}));
}

TEST(LayerNames, IdentifiersThatNameNoPass) {
  for (const char* good : {"plate", "_x", "Arm_2", "cryptoish", "rgbA"}) {
    EXPECT_EQ(layer_name_problem(good), "") << good;
  }
  for (const char* bad : {"", "2arm", "left arm", "arm-1", "ä", "rgba", "st", "coverage", "forward",
                          "motion", "Crypto", "CryptoObject"}) {
    EXPECT_NE(layer_name_problem(bad), "") << bad;
  }
}

TEST(LayerScene, TheLayersImagePartWithTheShotsTimeline) {
  const std::string text =
      "morphox: 1\n"
      "canvas: {size: [640, 480]}\n"
      "timeline: {fps: 30, interpolation: catmull-rom}\n"
      "layers:\n"
      "  - name: plate\n"
      "    image: plate.png\n"
      "  - name: body\n"
      "    image: body.png\n"
      "    cage: [[0, 0], [10, 0], [10, 10]]\n"
      "    keys: [{frame: 3, pose: rest}, {frame: 9, pose: {translate: [1, 2]}}]\n";
  SceneLoadResult r = testing::load_test_scene(text);
  ASSERT_TRUE(r.ok()) << testing::all_errors(r);
  const Scene s = layer_scene(r.scene, 1);
  EXPECT_TRUE(s.layers.empty());
  EXPECT_EQ(s.image, "/shots/a/body.png");
  EXPECT_EQ(s.cage.size(), 3u);
  ASSERT_EQ(s.timeline.keys.size(), 2u);
  EXPECT_EQ(s.timeline.fps.numerator, 30);
  EXPECT_EQ(s.timeline.interpolation, Interpolation::catmull_rom);
  EXPECT_EQ(s.timeline.frames.front(), 3);
  EXPECT_EQ(s.timeline.frames.back(), 9);
  EXPECT_EQ((*s.canvas.size)[0], 640);
  // The layer's fields are found at their own place in the file.
  EXPECT_EQ(location_of(s, "timeline.keys[1].pose").line, 10);
  EXPECT_EQ(location_of(s, "cage").line, 9);
  EXPECT_EQ(location_of(s, "image").line, 8);
}

}  // namespace
}  // namespace morphox
