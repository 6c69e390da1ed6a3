#include "renderer/preview/preview_subject.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "renderer/image/image_io.h"
#include "renderer/render/layered_shot.h"
#include "renderer/render/shot_frame.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

// A plate without a cage, a caged body keyed to move, an arm parented to it, hidden from
// frame 3.
PreparedShot three_layer_shot(const TempDir& dir) {
  write_frame(dir.file("src.png"), testing::pattern_image(24, 16), {});
  const std::string text =
      "morphox: 1\n"
      "canvas: {size: [96, 64]}\n"
      "layers:\n"
      "  - name: plate\n"
      "    image: src.png\n"
      "  - name: body\n"
      "    image: src.png\n"
      "    offset: [30, 20]\n"
      "    cage: [[0, 0], [24, 0], [24, 16], [0, 16]]\n"
      "    keys: [{frame: 1, pose: rest}, {frame: 4, pose: {translate: [6, 2]}}]\n"
      "  - name: arm\n"
      "    image: src.png\n"
      "    offset: [20, 4]\n"
      "    cage: [[0, 0], [10, 0], [10, 6]]\n"
      "    parent: body\n"
      "    visible: [{frame: 1, value: true}, {frame: 3, value: false}]\n"
      "timeline: {frames: 1-4}\n";
  SceneLoadResult loaded = load_scene_string(text, dir.file("shot.yaml"), dir.path().string());
  for (const Diagnostic& d : loaded.errors) ADD_FAILURE() << d.message;
  return prepare_layered_shot(loaded.scene, PrepareControl{});
}

TEST(PreviewSubject, ASingleImagesCageIsItsPosePlusTheCanvasOffset) {
  Scene scene = testing::make_scene({{4, 4}, {20, 4}, {20, 12}}, Exterior::clear);
  scene.canvas.offset = {3, 5};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(24, 16));
  const PreviewSubject subject = preview_subject(prepared);
  EXPECT_EQ(subject.width, prepared.settings.canvas_width);
  const std::vector<PreviewOutline> cages = subject.cages(1);
  ASSERT_EQ(cages.size(), 1u);
  EXPECT_EQ(cages[0].points, prepared.timeline.pose_at(1));
  EXPECT_EQ(cages[0].offset, (Vec2{3, 5}));
  const std::vector<PreviewMesh> meshes = subject.meshes(1);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].triangles.size(), prepared.mesh.triangles.size());
}

TEST(PreviewSubject, AShotShowsEveryVisibleCagedLayerWhereTheFramePlacesIt) {
  const TempDir dir;
  const PreparedShot shot = three_layer_shot(dir);
  const PreviewSubject subject = preview_subject(shot);
  EXPECT_EQ(subject.width, 96);
  EXPECT_EQ(subject.height, 64);
  EXPECT_EQ(testing::max_abs_difference(subject.render(2), render_shot_frame(shot, 2)), 0.0);
  for (int frame : {1, 2, 3, 4}) {
    const std::vector<LayerPlacement> placed = place_layers(shot, frame);
    const std::vector<PreviewOutline> cages = subject.cages(frame);
    const std::vector<PreviewMesh> meshes = subject.meshes(frame);
    // The plate has no cage; the arm is hidden from frame 3 (its mesh too).
    const std::size_t shown = frame < 3 ? 2 : 1;
    ASSERT_EQ(cages.size(), shown) << frame;
    ASSERT_EQ(meshes.size(), shown + 1) << frame;
    EXPECT_EQ(cages[0].points, placed[1].cage) << frame;
    if (shown == 2) EXPECT_EQ(cages[1].points, placed[2].cage) << frame;
  }
  // The body's cage moves with its keys: its first corner at its offset plus the translation.
  EXPECT_EQ(subject.cages(4)[0].points[0] + subject.cages(4)[0].offset, (Vec2{36, 22}));
}

}  // namespace
}  // namespace morphox
