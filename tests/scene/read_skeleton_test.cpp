// `skeleton:`, `weights:` and `attach:` (docs/scene-format.md "Skeleton"): every field read
// back, and every problem located at its line and column.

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
using testing::square_scene_head;

const std::string rig =
    "skeleton:\n"                                                           // 4
    "  bones:\n"                                                            // 5
    "    - {name: upper, head: [10, 50], tail: [50, 50]}\n"                 // 6
    "    - {name: fore, parent: upper, head: [50, 50], tail: [90, 50]}\n"   // 7
    "  ik:\n"                                                               // 8
    "    - {name: reach, bones: [upper, fore], bend: counter-clockwise}\n"  // 9
    "  keys:\n"                                                             // 10
    "    - frame: 1\n"                                                      // 11
    "      bones: {}\n"                                                     // 12
    "    - frame: 12\n"                                                     // 13
    "      bones:\n"                                                        // 14
    "        upper: {rotate: 35, translate: [0, -2], scale: 1.05}\n"        // 15
    "        fore: {scale: [1.5, 0.5]}\n"                                   // 16
    "      ik: {reach: {target: [60, 20], mix: 0.5}}\n"                     // 17
    "      ease: ease-in-out\n"                                             // 18
    "      interpolation: catmull-rom\n";                                   // 19

TEST(ReadSkeleton, EveryFieldReadBack) {
  SceneLoadResult r = load_test_scene(square_scene_head + rig +
                                      "weights: {auto: false, vertices: {0: {upper: 2, fore: "
                                      "2}}, groups: {rest: fore}}\n"
                                      "groups: {rest: [1, 2, 3]}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  const Scene& s = r.scene;
  ASSERT_TRUE(s.skeleton);
  EXPECT_TRUE(s.skinned);
  ASSERT_EQ(s.skeleton->bones.size(), 2u);
  EXPECT_EQ(s.skeleton->bones[1].name, "fore");
  EXPECT_EQ(s.skeleton->bones[1].parent, "upper");
  EXPECT_EQ(s.skeleton->bones[1].tail.x, 90.0);
  ASSERT_EQ(s.skeleton->ik.size(), 1u);
  EXPECT_EQ(s.skeleton->ik[0].bones[1], "fore");
  EXPECT_FALSE(s.skeleton->ik[0].clockwise);
  ASSERT_EQ(s.skeleton->keys.size(), 2u);
  const SkeletonKey& k = s.skeleton->keys[1];
  EXPECT_EQ(k.frame, 12);
  EXPECT_EQ(k.bones.at("upper").rotate, 35.0);
  EXPECT_EQ(k.bones.at("upper").translate.y, -2.0);
  EXPECT_EQ(k.bones.at("upper").scale.x, 1.05);
  EXPECT_EQ(k.bones.at("upper").scale.y, 1.05);
  EXPECT_EQ(k.bones.at("fore").scale.y, 0.5);
  EXPECT_EQ(k.ik.at("reach").target.x, 60.0);
  EXPECT_EQ(k.ik.at("reach").mix, 0.5);
  EXPECT_EQ(k.interpolation, Interpolation::catmull_rom);
  EXPECT_FALSE(k.ease.is_linear());
  EXPECT_FALSE(s.weights.automatic);
  EXPECT_EQ(s.weights.vertices.at(0).at("fore"), 2.0);
  EXPECT_EQ(s.weights.groups.at("rest"), "fore");
  EXPECT_EQ(location_of(s, "skeleton.keys[1].bones.upper.rotate").line, 15);
}

TEST(ReadSkeleton, ASceneWithoutOneIsUnchanged) {
  SceneLoadResult r = load_test_scene(square_scene_head);
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_FALSE(r.scene.skeleton);
  EXPECT_FALSE(r.scene.skinned);
}

TEST(ReadSkeleton, ErrorsAreLocated) {
  const std::string head = square_scene_head + "skeleton:\n  bones:\n";  // bones from line 6
  expect_one_error(head + "    - {name: a, head: [1, 1], tail: [1, 1]}\n", 6, 37, "zero length");
  expect_one_error(head + "    - {name: a, parent: b, head: [0, 0], tail: [1, 1]}\n", 6, 25,
                   "no bone named 'b'");
  expect_one_error(head +
                       "    - {name: a, parent: b, head: [0, 0], tail: [1, 1]}\n"
                       "    - {name: b, parent: a, head: [0, 0], tail: [1, 1]}\n",
                   6, 25, "cycle");
  expect_one_error(head +
                       "    - {name: a, head: [0, 0], tail: [1, 1]}\n"
                       "    - {name: a, head: [0, 0], tail: [2, 1]}\n",
                   7, 14, "already given");
  const std::string two = head +
                          "    - {name: a, head: [0, 0], tail: [1, 1]}\n"   // 6
                          "    - {name: b, head: [1, 1], tail: [2, 1]}\n";  // 7
  expect_one_error(two + "  ik: [{name: r, bones: [a, b]}]\n", 8, 25, "not a child of 'a'");
  expect_one_error(two + "  ik: [{name: r, bones: [a, c]}]\n", 8, 25, "no bone named 'c'");
  expect_one_error(two + "  keys: [{frame: 1, bones: {c: {rotate: 1}}}]\n", 8, 32,
                   "no bone named 'c'");
  expect_one_error(two + "  keys: [{frame: 1, bones: {}, ik: {r: {target: [0, 0]}}}]\n", 8, 40,
                   "no IK constraint named 'r'");
  expect_one_error(two + "  keys: [{frame: 3, bones: {}}, {frame: 2, bones: {}}]\n", 8, 41,
                   "increase strictly");
  expect_one_error(two + "  keys: [{frame: 1, bones: {}, interpolation: arap}]\n", 8, 47,
                   "arap interpolates cages");
  expect_one_error(two + "weights: {vertices: {0: {a: 0}}}\n", 8, 25, "sum to a positive");
  expect_one_error(two + "weights: {vertices: {7: {a: 1}}}\n", 8, 25, "no vertex 7");
  expect_one_error(two + "weights: {vertices: {0: {c: 1}}}\n", 8, 29, "no bone named 'c'");
  expect_one_error(two + "weights: {auto: false, vertices: {0: {a: 1}}}\n", 8, 17,
                   "vertex 1 has none");
  expect_one_error(square_scene_head + "weights: auto\n", 4, 10, "no skeleton");
}

const std::string shot =
    "morphox: 1\n"                                                             // 1
    "canvas: {size: [400, 300]}\n"                                             // 2
    "skeleton: {bones: [{name: spine, head: [100, 200], tail: [100, 50]}]}\n"  // 3
    "layers:\n"                                                                // 4
    "  - name: body\n"                                                         // 5
    "    image: body.png\n"                                                    // 6
    "    offset: [50, 20]\n"                                                   // 7
    "    cage: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"                     // 8
    "  - name: hat\n"                                                          // 9
    "    image: hat.png\n"                                                     // 10
    "    cage: [[0, 0], [10, 0], [10, 10], [0, 10]]\n"                         // 11
    "    attach: spine\n";                                                     // 12

TEST(ReadSkeleton, LayersAreSkinnedUnlessAttachedOrParented) {
  SceneLoadResult r = load_test_scene(shot + "  - {name: plate, image: plate.png}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.layers[1].attach, "spine");
  EXPECT_TRUE(layer_is_skinned(r.scene, 0));
  EXPECT_FALSE(layer_is_skinned(r.scene, 1));  // attached
  EXPECT_FALSE(layer_is_skinned(r.scene, 2));  // no cage
  const Scene body = layer_scene(r.scene, 0);
  EXPECT_TRUE(body.skinned);
  ASSERT_TRUE(body.skeleton);
  EXPECT_EQ(body.skin_offset.value.x, 50.0);
  EXPECT_EQ(location_of(body, "skeleton.bones[0]").line, 3);
  EXPECT_FALSE(layer_scene(r.scene, 1).skinned);
}

TEST(ReadSkeleton, LayerErrorsAreLocated) {
  expect_one_error(shot + "    weights: auto\n", 13, 14, "exclude each other");
  expect_one_error(shot + "    parent: body\n", 12, 13, "not both");
  SceneLoadResult r = load_test_scene(
      "morphox: 1\ncanvas: {size: [4, 3]}\nlayers:\n  - {name: a, image: a.png, attach: x}\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_NE(r.errors[0].message.find("no skeleton"), std::string::npos);
}

}  // namespace
}  // namespace morphox
