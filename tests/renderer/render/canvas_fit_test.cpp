// `canvas: {size: fit}` (renderer/render/canvas_fit.h): the window holds every drawn pixel of
// every frame and is no larger than needed (plus the margin, plus at most a pixel).
#include "renderer/render/canvas_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "morphox/errors.h"
#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/shot_frame.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

struct PixelBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);  // inclusive
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

// The pixels with alpha > 0, shifted by `origin` (whole pixels).
void add_drawn(const Image& image, Vec2 origin, PixelBox& box) {
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.at(x, y)[3] > 0.0f) box.add(x + int(origin.x), y + int(origin.y));
    }
  }
}

Scene load_in(const TempDir& dir, const std::string& text) {
  SceneLoadResult loaded = load_scene_string(text, dir.file("scene.yaml"), dir.path().string());
  for (const Diagnostic& d : loaded.errors) ADD_FAILURE() << d.message;
  return std::move(loaded.scene);
}

// The source is opaque to its edges (alpha ≥ 0.5), so the drawn pixels are the alpha > 0 ones.
const char* const kSquash = R"(morphox: 1
image: src.exr
canvas: {size: fit, margin: MARGIN}
cage: [[6, 8], [30, 4], [58, 10], [50, 24], [59, 42], [32, 36], [20, 44], [10, 30]]
sampling: {filter: bilinear}
timeline:
  frames: 1-9
  keys:
    - {frame: 1, pose: rest}
    - {frame: 5, pose: {scale: {by: [1.6, 0.6], pivot: [0, 0]}}}
    - {frame: 9, pose: {translate: [-30, 12]}}
)";

std::string with_margin(const char* text, const std::string& margin) {
  std::string s = text;
  s.replace(s.find("MARGIN"), 6, margin);
  return s;
}

TEST(CanvasFit, TheWindowHoldsEveryDrawnPixelOfEveryFrameAndNoMore) {
  const TempDir dir;
  FrameWriteSettings exr;
  exr.depth = OutputDepth::float32;
  ASSERT_TRUE(write_frame(dir.file("src.exr"), testing::pattern_image(64, 48), exr));
  for (double margin : {0.0, 3.0, 2.5}) {
    const Scene scene = load_in(dir, with_margin(kSquash, std::to_string(margin)));
    PreparedScene prepared = prepare_scene(scene);
    const ShotWindow window = fit_window(prepared, scene);
    apply_window(prepared, scene, window);
    PixelBox drawn;
    for (int frame : scene.timeline.frames) {
      const Image image = render_frame(prepared, frame);
      ASSERT_EQ(image.width(), window.width);
      ASSERT_EQ(image.height(), window.height);
      add_drawn(image, window.origin, drawn);
    }
    // Every drawn pixel lies margin inside the window …
    EXPECT_GE(drawn.x0 - window.origin.x, std::floor(margin)) << margin;
    EXPECT_GE(drawn.y0 - window.origin.y, std::floor(margin)) << margin;
    EXPECT_GE(window.origin.x + window.width - 1 - drawn.x1, std::floor(margin)) << margin;
    EXPECT_GE(window.origin.y + window.height - 1 - drawn.y1, std::floor(margin)) << margin;
    // … and the window is no larger than that plus a pixel on each side.
    EXPECT_LE(window.width, drawn.x1 - drawn.x0 + 1 + 2 * int(std::ceil(margin)) + 2) << margin;
    EXPECT_LE(window.height, drawn.y1 - drawn.y0 + 1 + 2 * int(std::ceil(margin)) + 2) << margin;
    // The squash reaches left of x = 0 (frame 9 moves it 30 px left): the origin follows.
    EXPECT_LT(window.origin.x, 0.0);
  }
}

TEST(CanvasFit, AShotFitsEveryVisibleLayerAtItsPlacement) {
  const TempDir dir;
  FrameWriteSettings exr;
  exr.depth = OutputDepth::float32;
  ASSERT_TRUE(write_frame(dir.file("a.exr"), testing::pattern_image(64, 48), exr));
  ASSERT_TRUE(write_frame(dir.file("b.exr"), testing::pattern_image(20, 20), exr));
  const Scene scene = load_in(dir, R"(morphox: 1
canvas: {size: fit, margin: 1}
timeline: {frames: 1-6}
layers:
  - name: a
    image: a.exr
    offset: [{frame: 1, value: [100, 50]}, {frame: 6, value: [160, 40]}]
    cage: [[6, 8], [30, 4], [58, 10], [50, 24], [59, 42], [32, 36], [20, 44], [10, 30]]
    keys:
      - {frame: 1, pose: rest}
      - {frame: 6, pose: {rotate: {degrees: 30}}}
  - name: hidden
    image: b.exr
    offset: [-500, -500]
    visible: false
)");
  const PreparedShot shot = prepare_layered_shot(scene, PrepareControl{});
  PixelBox drawn;
  for (int frame : scene.timeline.frames) {
    add_drawn(render_shot_frame(shot, frame), shot.window.origin, drawn);
  }
  // The hidden layer far up-left does not count; the moving one is held with its margin.
  EXPECT_GT(shot.window.origin.x, 90.0);
  EXPECT_GE(drawn.x0 - shot.window.origin.x, 1.0);
  EXPECT_GE(drawn.y0 - shot.window.origin.y, 1.0);
  EXPECT_GE(shot.window.origin.x + shot.window.width - 1 - drawn.x1, 1.0);
  EXPECT_GE(shot.window.origin.y + shot.window.height - 1 - drawn.y1, 1.0);
  EXPECT_LE(shot.window.width, drawn.x1 - drawn.x0 + 1 + 2 + 2);
  EXPECT_LE(shot.window.height, drawn.y1 - drawn.y0 + 1 + 2 + 2);
}

TEST(CanvasFit, AWindowBeyondWhatIsRenderedIsAnErrorAtCanvasSize) {
  const TempDir dir;
  FrameWriteSettings exr;
  exr.depth = OutputDepth::float32;
  ASSERT_TRUE(write_frame(dir.file("src.exr"), testing::pattern_image(64, 48), exr));
  std::string text = with_margin(kSquash, "0");
  text.replace(text.find("translate: [-30, 12]"), 20, "translate: [900000, 900000]");
  const Scene scene = load_in(dir, text);
  const PreparedScene prepared = prepare_scene(scene);
  try {
    fit_window(prepared, scene);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].field, "canvas.size");
    EXPECT_EQ(e.diagnostics()[0].location.line, 3);
    EXPECT_NE(e.diagnostics()[0].message.find("'fit' would make a"), std::string::npos)
        << e.diagnostics()[0].message;
  }
}

}  // namespace
}  // namespace morphox
