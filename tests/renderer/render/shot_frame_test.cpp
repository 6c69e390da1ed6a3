// Frames of a layered shot (renderer/render/shot_frame.h): the composite is the `over` of the
// layers rendered alone, draw order follows its keys, parents carry their children's cages by
// their mean value map exactly, and the Cryptomatte's coverages add up to the composite.
#include "renderer/render/shot_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "morphox/errors.h"
#include "renderer/composite/cryptomatte.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/image/image_io.h"
#include "renderer/render/deformed_mesh.h"
#include "scene/layers.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

// A solid-colour image (linear premultiplied), opaque.
Image solid(int width, int height, float r, float g, float b) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = 1.0f;
    }
  }
  return image;
}

// Writes `image` as a float EXR (read back exactly) into `dir`.
void write_source(const TempDir& dir, const std::string& name, const Image& image) {
  FrameWriteSettings settings;
  settings.depth = OutputDepth::float32;
  ASSERT_TRUE(write_frame(dir.file(name), image, settings));
}

Scene load_in(const TempDir& dir, const std::string& text) {
  SceneLoadResult loaded = load_scene_string(text, dir.file("shot.yaml"), dir.path().string());
  for (const Diagnostic& d : loaded.errors) ADD_FAILURE() << d.message;
  return std::move(loaded.scene);
}

PreparedShot prepare_in(const TempDir& dir, const std::string& text) {
  return prepare_layered_shot(load_in(dir, text), PrepareControl{});
}

// A plate, a caged body that moves, squashes and fades, an arm parented to it that swings,
// and a draw-order swap at frame 4.
const char* const kShot = R"(morphox: 1
canvas: {size: [96, 80], background: [0.05, 0.1, 0.2, 1]}
timeline: {fps: 24, frames: 1-6}
layers:
  - name: plate
    image: plate.exr
    offset: [4, 2]
  - name: body
    image: body.exr
    offset: [{frame: 1, value: [10, 8]}, {frame: 6, value: [20.5, 12.25], ease: ease-in-out}]
    cage: [[6, 8], [30, 4], [58, 10], [50, 24], [59, 42], [32, 36], [20, 44], [10, 30]]
    sampling: {filter: bicubic}
    keys:
      - {frame: 1, pose: rest}
      - {frame: 6, pose: {scale: {by: [1.2, 0.8]}}}
    opacity: [{frame: 1, value: 1}, {frame: 6, value: 0.4}]
  - name: arm
    image: arm.exr
    offset: [30, 20]
    cage: [[0, 0], [24, 0], [24, 10], [0, 10]]
    coordinates: {exterior: clear}
    parent: body
    keys:
      - {frame: 1, pose: rest}
      - {frame: 6, pose: {rotate: {degrees: 40, pivot: [2, 5]}}}
order:
  - {frame: 1, layers: [plate, arm, body]}
  - {frame: 4, layers: [plate, body, arm]}
)";

void write_shot_sources(const TempDir& dir) {
  write_source(dir, "plate.exr", testing::pattern_image(80, 70));
  write_source(dir, "body.exr", testing::pattern_image(64, 48));
  write_source(dir, "arm.exr", solid(24, 10, 0.8f, 0.3f, 0.1f));
}

// back = front over back, as the test's own reference.
void over_into(const Image& front, Image& back) {
  for (std::size_t k = 0; k < back.pixels().size(); k += 4) {
    const float keep = 1.0f - front.pixels()[k + 3];
    for (int c = 0; c < 4; ++c) {
      back.pixels()[k + c] = front.pixels()[k + c] + back.pixels()[k + c] * keep;
    }
  }
}

TEST(ShotFrame, CompositeIsTheOverOfTheLayersRenderedAloneInTheirKeyedOrder) {
  const TempDir dir;
  write_shot_sources(dir);
  const PreparedShot shot = prepare_in(dir, kShot);
  ASSERT_EQ(shot.layers.size(), 3u);
  for (int frame = 1; frame <= 6; ++frame) {
    const Image composite = render_shot_frame(shot, frame);
    ASSERT_EQ(composite.width(), 96);
    ASSERT_EQ(composite.height(), 80);
    Image expected(96, 80);
    for (std::size_t k = 0; k < expected.pixels().size(); k += 4) {
      const float bg[4] = {0.05f, 0.1f, 0.2f, 1.0f};
      for (int c = 0; c < 4; ++c) expected.pixels()[k + c] = bg[c];
    }
    // The order keys, as the test reads the scene: the arm behind the body until frame 4.
    const std::vector<std::size_t> order =
        frame < 4 ? std::vector<std::size_t>{0, 2, 1} : std::vector<std::size_t>{0, 1, 2};
    for (std::size_t i : order) {
      const Image alone = render_shot_frame(shot, frame, LayerSelection{i});
      over_into(alone, expected);
    }
    EXPECT_LE(testing::max_abs_difference(composite, expected), 1e-6) << "frame " << frame;
  }
}

TEST(ShotFrame, ACarriedLayerKeepsItsTableInCoordinateForm) {
  // A 48-vertex cage without keys: alone, its table is the smaller pose basis (no directions);
  // carried by a parent its frames are no combinations of its keys, so it keeps coordinates.
  const TempDir dir;
  write_shot_sources(dir);
  std::string ring = "[";
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / 48;
    ring += (k ? ", [" : "[") + std::to_string(32 + 30 * std::cos(a)) + ", " +
            std::to_string(24 + 22 * std::sin(a)) + "]";
  }
  ring += "]";
  const PreparedShot shot = prepare_in(dir,
                                       "morphox: 1\n"
                                       "canvas: {size: [200, 120]}\n"
                                       "layers:\n"
                                       "  - name: root\n"
                                       "    image: body.exr\n"
                                       "    cage: " +
                                           ring +
                                           "\n"
                                           "  - name: child\n"
                                           "    image: body.exr\n"
                                           "    offset: [80, 10]\n"
                                           "    parent: root\n"
                                           "    cage: " +
                                           ring +
                                           "\n"
                                           "timeline: {frames: 1-2}\n");
  EXPECT_TRUE(shot.layers[0].prepared.table.basis.has_value());
  EXPECT_FALSE(shot.layers[1].prepared.table.basis.has_value());
}

TEST(ShotFrame, ACancelledFrameThrowsAndAnUnsetFlagChangesNothing) {
  const TempDir dir;
  write_shot_sources(dir);
  const PreparedShot shot = prepare_in(dir, kShot);
  std::atomic<bool> cancel{false};
  EXPECT_EQ(testing::max_abs_difference(render_shot_frame(shot, 3, {}, &cancel),
                                        render_shot_frame(shot, 3)),
            0.0);
  cancel = true;
  EXPECT_THROW(render_shot_frame(shot, 3, {}, &cancel), Cancelled);
  EXPECT_THROW(render_shot_frame(shot, 3, LayerSelection{1}, &cancel), Cancelled);
  EXPECT_THROW(render_shot_frame_with_passes(shot, 3, {Pass::rgba, Pass::st, Pass::cryptomatte}, {},
                                             &cancel),
               Cancelled);
}

TEST(ShotFrame, ALayerAloneIsAfterItsOpacityOnATransparentCanvas) {
  const TempDir dir;
  write_shot_sources(dir);
  const PreparedShot shot = prepare_in(dir, kShot);
  // The plate is static and opaque: alone it is its image at its offset, exactly.
  const Image plate = render_shot_frame(shot, 1, LayerSelection{0});
  const Image source = testing::pattern_image(80, 70);
  EXPECT_EQ(plate.at(0, 0)[3], 0.0f);  // left of the offset: transparent, no background
  for (int y = 2; y < 72; y += 7) {
    for (int x = 4; x < 84; x += 9) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(plate.at(x, y)[c], source.at(x - 4, y - 2)[c], 1e-5) << x << "," << y;
      }
    }
  }
  // The body's opacity is 0.4 at frame 6: its alpha is at most 0.4 there.
  const Image body = render_shot_frame(shot, 6, LayerSelection{1});
  float peak = 0.0f;
  for (std::size_t k = 3; k < body.pixels().size(); k += 4) peak = std::max(peak, body.pixels()[k]);
  EXPECT_GT(peak, 0.2f);
  EXPECT_LE(peak, 0.4f + 1e-6f);
}

TEST(ShotFrame, DrawOrderFollowsItsKeys) {
  const TempDir dir;
  write_source(dir, "red.exr", solid(20, 20, 1.0f, 0.0f, 0.0f));
  write_source(dir, "blue.exr", solid(20, 20, 0.0f, 0.0f, 1.0f));
  const PreparedShot shot = prepare_in(dir, R"(morphox: 1
canvas: {size: [40, 30]}
timeline: {frames: 1-5}
layers:
  - {name: red, image: red.exr, offset: [2, 2]}
  - {name: blue, image: blue.exr, offset: [12, 6]}
order:
  - {frame: 1, layers: [red, blue]}
  - {frame: 3, layers: [blue, red]}
  - {frame: 5, layers: [red, blue]}
)");
  for (int frame = 1; frame <= 5; ++frame) {
    const Image image = render_shot_frame(shot, frame);
    const float* overlap = image.at(16, 12);  // inside both
    const bool red_in_front = frame == 3 || frame == 4;
    EXPECT_NEAR(overlap[0], red_in_front ? 1.0f : 0.0f, 1e-6) << frame;
    EXPECT_NEAR(overlap[2], red_in_front ? 0.0f : 1.0f, 1e-6) << frame;
    EXPECT_NEAR(image.at(4, 4)[0], 1.0f, 1e-6);    // red alone
    EXPECT_NEAR(image.at(30, 24)[2], 1.0f, 1e-6);  // blue alone
  }
}

// The mean value map of `rest` onto `posed` at p, summed here from the coordinates.
Vec2 reference_map(const std::vector<Vec2>& rest, const std::vector<Vec2>& posed, Vec2 p) {
  std::vector<double> lambda(rest.size());
  mean_value_coordinates(rest, p, lambda);
  Vec2 out{0.0, 0.0};
  for (std::size_t i = 0; i < rest.size(); ++i) {
    out.x += lambda[i] * posed[i].x;
    out.y += lambda[i] * posed[i].y;
  }
  return out;
}

TEST(ShotFrame, ParentChainsCarryTheirChildrensCagesByTheirMeanValueMapsExactly) {
  const TempDir dir;
  write_source(dir, "a.exr", testing::pattern_image(64, 48));
  write_source(dir, "b.exr", testing::pattern_image(30, 20));
  write_source(dir, "c.exr", testing::pattern_image(12, 12));
  const Scene scene = load_in(dir, R"(morphox: 1
canvas: {size: [120, 100]}
timeline: {frames: 1-5}
layers:
  - name: a
    image: a.exr
    offset: [{frame: 1, value: [10, 10]}, {frame: 5, value: [30, 15]}]
    cage: [[6, 8], [30, 4], [58, 10], [50, 24], [59, 42], [32, 36], [20, 44], [10, 30]]
    keys:
      - {frame: 1, pose: rest}
      - {frame: 5, pose: {scale: {by: [1.3, 0.7], pivot: [30, 20]}}}
  - name: b
    image: b.exr
    parent: a
    offset: [20, 12]
    cage: [[0, 0], [30, 0], [30, 20], [0, 20]]
    keys:
      - {frame: 1, pose: rest}
      - {frame: 5, pose: {rotate: {degrees: 25, pivot: [0, 10]}}}
  - name: c
    image: c.exr
    parent: b
    offset: [{frame: 1, value: [14, 4]}, {frame: 5, value: [18, 6]}]
    cage: [[0, 0], [12, 0], [12, 12], [0, 12]]
    keys:
      - {frame: 1, pose: rest}
      - {frame: 5, pose: {scale: {by: 0.5}}}
)");
  const PreparedShot shot = prepare_layered_shot(scene, PrepareControl{});
  for (double t : {1.0, 2.5, 4.0, 5.0}) {
    const std::vector<LayerPlacement> placed = place_layers(shot, t);
    // a: its own pose at its offset.
    std::vector<Vec2> a = TimelineEvaluator(layer_scene(scene, 0)).pose_at(t);
    const Vec2 a_offset = value_at(scene.layers[0].offset, t);
    for (Vec2& v : a) v += a_offset;
    // b and c: own pose plus offset, in the parent's rest space, mapped by the parent.
    std::vector<Vec2> b, c;
    for (Vec2 v : TimelineEvaluator(layer_scene(scene, 1)).pose_at(t)) {
      b.push_back(reference_map(scene.layers[0].cage, a, v + value_at(scene.layers[1].offset, t)));
    }
    for (Vec2 v : TimelineEvaluator(layer_scene(scene, 2)).pose_at(t)) {
      c.push_back(reference_map(scene.layers[1].cage, b, v + value_at(scene.layers[2].offset, t)));
    }
    for (const auto& [layer, expected] : {std::pair{0, a}, std::pair{1, b}, std::pair{2, c}}) {
      const std::vector<Vec2>& got = placed[std::size_t(layer)].cage;
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_NEAR(got[k].x, expected[k].x, 1e-9) << layer << " vertex " << k << " t " << t;
        EXPECT_NEAR(got[k].y, expected[k].y, 1e-9) << layer << " vertex " << k << " t " << t;
      }
      // And the drawn mesh's cage vertices land there (the table is float: 1e-4 px).
      const PreparedLayer& prepared = shot.layers[std::size_t(layer)];
      const LayerPlacement& p = placed[std::size_t(layer)];
      const std::vector<Vec2> drawn = deformed_canvas_vertices(prepared.prepared, p.pose, p.shift);
      for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_NEAR(drawn[k].x, expected[k].x, 1e-4) << layer << " drawn vertex " << k;
        EXPECT_NEAR(drawn[k].y, expected[k].y, 1e-4) << layer << " drawn vertex " << k;
      }
    }
  }
}

TEST(ShotFrame, PassesWriteEachLayerAloneItsDataPassesAndACryptomatteThatAddsUp) {
  const TempDir dir;
  write_shot_sources(dir);
  std::string text = kShot;
  // Over a transparent background, the coverages add up to the composite's alpha.
  text.replace(text.find("background: [0.05, 0.1, 0.2, 1]"), 31, "background: [0, 0, 0, 0]");
  const PreparedShot shot = prepare_in(dir, text);
  for (int frame : {2, 5}) {
    const ShotFrame out = render_shot_frame_with_passes(
        shot, frame, {Pass::rgba, Pass::layers, Pass::st, Pass::cryptomatte});
    const Image composite = render_shot_frame(shot, frame);
    EXPECT_LE(testing::max_abs_difference(out.rgba, composite), 0.0);
    std::vector<std::string> names;
    for (const PassPlane& p : out.planes) names.push_back(p.layer);
    EXPECT_EQ(names,
              (std::vector<std::string>{"plate", "plate.st", "body", "body.st", "arm", "arm.st",
                                        "CryptoObject00", "CryptoObject01", "CryptoObject02"}));
    // Each layer's RGBA is the layer alone.
    for (std::size_t i = 0; i < 3; ++i) {
      const Image alone = render_shot_frame(shot, frame, LayerSelection{i});
      const PassPlane& plane = out.planes[2 * i];
      ASSERT_EQ(plane.values.size(), alone.pixels().size());
      EXPECT_TRUE(std::equal(plane.values.begin(), plane.values.end(), alone.pixels().begin()))
          << plane.layer;
    }
    // Cryptomatte: ids are the names' hashes, ranks sorted by coverage, sums = composite alpha.
    std::vector<float> ids;
    for (const char* name : {"plate", "body", "arm"}) ids.push_back(cryptomatte_id(name).value());
    const std::size_t pixels = std::size_t(96) * 80;
    double worst = 0.0;
    for (std::size_t px = 0; px < pixels; ++px) {
      double sum = 0.0;
      float previous = 2.0f;
      for (int g = 0; g < 3; ++g) {
        const std::vector<float>& v = out.planes[6 + std::size_t(g)].values;
        for (int r = 0; r < 2; ++r) {
          const float id = v[4 * px + 2 * std::size_t(r)];
          const float coverage = v[4 * px + 2 * std::size_t(r) + 1];
          if (coverage == 0.0f) {
            EXPECT_EQ(id, 0.0f);
            continue;
          }
          EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end());
          EXPECT_LE(coverage, previous);
          previous = coverage;
          sum += coverage;
        }
      }
      worst = std::max(worst, std::abs(sum - double(composite.pixels()[4 * px + 3])));
    }
    EXPECT_LE(worst, 1e-6) << frame;
    ASSERT_EQ(out.attributes.size(), 4u);
    EXPECT_EQ(out.attributes[3].name,
              "cryptomatte/" + cryptomatte_key("CryptoObject") + "/manifest");
    EXPECT_EQ(out.attributes[3].value, "{\"plate\":\"" + cryptomatte_id("plate").hex() +
                                           "\",\"body\":\"" + cryptomatte_id("body").hex() +
                                           "\",\"arm\":\"" + cryptomatte_id("arm").hex() + "\"}");
  }
}

TEST(ShotFrame, AnInvisibleLayerIsNotDrawnButKeepsItsChannelsAndCarriesItsChildren) {
  const TempDir dir;
  write_shot_sources(dir);
  std::string text = kShot;
  text.replace(text.find("  - name: arm\n"), 14,
               "    visible: [{frame: 1, value: true}, {frame: 3, value: false}]\n  - name: arm\n");
  const PreparedShot shot = prepare_in(dir, text);
  const ShotFrame out = render_shot_frame_with_passes(shot, 4, {Pass::rgba, Pass::layers});
  const PassPlane& body = out.planes[1];
  ASSERT_EQ(body.layer, "body");
  EXPECT_TRUE(std::all_of(body.values.begin(), body.values.end(), [](float v) { return v == 0; }));
  const PassPlane& arm = out.planes[2];
  EXPECT_TRUE(std::any_of(arm.values.begin(), arm.values.end(), [](float v) { return v > 0; }));
}

}  // namespace
}  // namespace morphox
