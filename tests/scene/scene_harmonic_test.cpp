// Scene rules for harmonic coordinates: supported, exterior clear only.

#include <gtest/gtest.h>

#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

const std::string& head = testing::square_scene_head;

TEST(SceneHarmonic, IsSupportedForwardAndInverse) {
  for (const char* mapping : {"forward", "inverse"}) {
    const SceneLoadResult r = load_scene_string(
        head + "coordinates: {method: harmonic, mapping: " + mapping + ", mesh: {spacing: 4}}\n",
        "s.yaml", "/shots/a");
    EXPECT_TRUE(r.ok()) << mapping << (r.errors.empty() ? "" : r.errors[0].message);
    EXPECT_EQ(r.scene.coordinates.exterior, Exterior::clear);
  }
}

TEST(SceneHarmonic, ExteriorDeformIsRefusedAtTheField) {
  const SceneLoadResult r = load_scene_string(
      head + "coordinates: {method: harmonic, exterior: deform}\n", "s.yaml", "/shots/a");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].location.line, 4);
  EXPECT_EQ(r.errors[0].location.column, 43);
  EXPECT_NE(r.errors[0].message.find("'deform' is not available for harmonic coordinates"),
            std::string::npos)
      << r.errors[0].message;
}

TEST(SceneHarmonic, ValidateAcceptsHarmonicBuiltInCode) {
  Scene scene;
  scene.cage = {{0, 0}, {1, 0}, {0, 1}};
  scene.coordinates.method = CoordinateMethod::harmonic;
  scene.coordinates.exterior = Exterior::clear;
  EXPECT_TRUE(validate_scene(scene).empty());
  scene.coordinates.exterior = Exterior::deform;
  EXPECT_EQ(validate_scene(scene).size(), 1u);
}

}  // namespace
}  // namespace morphox
