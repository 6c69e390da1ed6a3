// Layers on a skeleton (renderer/render/layer_placement.h, docs/scene-format.md "Skeleton"):
// a skinned layer's cage and an attached layer's cage follow the bone, in canvas pixels.

#include "renderer/render/layer_placement.h"

#include <gtest/gtest.h>

#include "scene/scene_io.h"
#include "scene/skinning.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;

const char* rig_shot = R"(morphox: 1
canvas: {size: [400, 300]}
skeleton:
  bones:
    - {name: arm, head: [100, 100], tail: [200, 100]}
  keys:
    - {frame: 1, bones: {}}
    - {frame: 11, bones: {arm: {rotate: 170, translate: [5, -3]}}}
layers:
  - name: body
    image: body.png
    offset: [60, 70]
    cage: [[0, 0], [160, 0], [160, 60], [0, 60]]
  - name: hat
    image: hat.png
    offset: [190, 90]
    cage: [[0, 0], [20, 0], [20, 20], [0, 20]]
    attach: arm
)";

TEST(LayerPlacement, SkinnedAndAttachedLayersFollowTheBone) {
  const SceneLoadResult r = load_scene_string(rig_shot, "s.yaml", "/nowhere");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& shot = r.scene;
  const ShotMotion motion = shot_motion(shot);
  ASSERT_TRUE(motion.skeleton);
  ASSERT_NE(motion.layers[0].timeline.skinning(), nullptr);  // skinned
  EXPECT_EQ(motion.layers[1].timeline.skinning(), nullptr);  // attached instead
  EXPECT_EQ(motion.layers[1].attach, 0);
  for (double t : {1.0, 3.5, 11.0}) {
    const BoneMatrix bone = motion.skeleton->world_at(t)[0];
    const std::vector<LayerPlacement> placed = place_layers(shot, motion, t, {4, 2});
    for (std::size_t i = 0; i < 2; ++i) {
      const Layer& layer = shot.layers[i];
      for (std::size_t k = 0; k < layer.cage.size(); ++k) {
        // One bone: every vertex rides on it rigidly.
        const Vec2 expected = bone(layer.cage[k] + layer.offset.value);
        EXPECT_NEAR(placed[i].cage[k].x, expected.x, 1e-9) << i << " " << t;
        EXPECT_NEAR(placed[i].cage[k].y, expected.y, 1e-9) << i << " " << t;
        // Drawn as pose + shift onto the window.
        const Vec2 drawn = placed[i].pose[k] + placed[i].shift;
        EXPECT_NEAR(drawn.x, expected.x - 4, 1e-9);
        EXPECT_NEAR(drawn.y, expected.y - 2, 1e-9);
      }
    }
  }
}

TEST(LayerPlacement, WithoutASkeletonNothingChanges) {
  std::string text = rig_shot;
  text.erase(text.find("skeleton:"), text.find("layers:") - text.find("skeleton:"));
  text.erase(text.find("    attach: arm\n"));
  const SceneLoadResult r = load_scene_string(text, "s.yaml", "/nowhere");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const ShotMotion motion = shot_motion(r.scene);
  EXPECT_FALSE(motion.skeleton);
  EXPECT_EQ(motion.layers[0].timeline.skinning(), nullptr);
  const std::vector<LayerPlacement> placed = place_layers(r.scene, motion, 11.0);
  EXPECT_EQ(placed[0].cage[1].x, 160.0 + 60.0);
}

}  // namespace
}  // namespace morphox
