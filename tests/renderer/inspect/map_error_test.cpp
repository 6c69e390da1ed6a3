#include "renderer/inspect/map_error.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/scene_io.h"
#include "tests/renderer/render/green_scenes.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The accuracy target: with default mesh settings the rendered map is within 0.1 px
// of the exact mean value map.
constexpr double kTargetPx = 0.1;

Scene load_example(const std::string& name) {
  SceneLoadResult r =
      load_scene_file(std::string(MORPHOX_SOURCE_DIR) + "/examples/" + name + "/scene.yaml");
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : format_diagnostic(r.errors.front()));
  return r.scene;
}

void expect_within_target(const Scene& scene, int width, int height,
                          const std::vector<double>& frames) {
  const PreparedScene prepared = prepare_scene(scene, Image(width, height));
  for (double frame : frames) {
    const MapError e = measure_map_error(prepared, prepared.timeline.pose_at(frame));
    EXPECT_LT(e.max_px, kTargetPx) << "frame " << frame << " median " << e.median_px;
    EXPECT_GT(e.samples, 1000u);
  }
}

TEST(MapError, StarToCircleExampleIsWithinTarget) {
  expect_within_target(load_example("01_star_to_circle"), 512, 512, {12, 24, 36, 48});
}

TEST(MapError, LToRectangleExampleIsWithinTarget) {
  expect_within_target(load_example("02_l_to_rectangle"), 256, 256, {12, 24});
}

TEST(MapError, FullHdNonAffinePoseIsWithinTarget) {
  // A 32-vertex star filling a 1920 × 1080 frame, every vertex pushed up to 100 px.
  std::vector<Vec2> cage;
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * kPi * k / 32, r = k % 2 ? 380.0 : 520.0;
    cage.push_back({960 + 1.6 * r * std::cos(a), 540 + r * std::sin(a) * 0.95});
  }
  Scene scene = testing::make_scene(cage, Exterior::deform);
  Pose pose = cage;
  for (int k = 0; k < 32; ++k) {
    pose[k] += Vec2{100 * std::sin(1.7 * k + 0.3), 100 * std::cos(2.3 * k + 1.1)} * 0.7071;
  }
  scene.timeline.keys.resize(1);
  scene.timeline.keys[0].pose.base = PoseSpec::Base::vertices;
  scene.timeline.keys[0].pose.vertices = pose;
  const PreparedScene prepared = prepare_scene(scene, Image(1920, 1080));
  const MapError e = measure_map_error(prepared, pose);
  EXPECT_LT(e.max_px, kTargetPx) << "median " << e.median_px;
}

TEST(MapError, AffinePoseHasNoError) {
  const std::vector<Vec2> cage = {{10, 10}, {90, 20}, {70, 60}, {40, 45}, {15, 80}};
  const Scene scene = testing::make_scene(cage, Exterior::deform);
  const PreparedScene prepared = prepare_scene(scene, Image(100, 100));
  Pose pose;
  for (Vec2 v : cage) pose.push_back({0.8 * v.x - 0.3 * v.y + 5, 0.2 * v.x + 1.1 * v.y - 7});
  // Float table (coordinate_table.h): 2⁻²⁴ · Σ|c| · motion, far below the 1/256 px grid.
  EXPECT_LT(measure_map_error(prepared, pose).max_px, 1e-4);
}

// The Green map of the arrow cage, closed and continued through two edges (green_render_test.cpp).
TEST(GreenRender, RenderedMapIsWithinTargetOfTheExactGreenMap) {
  for (const std::vector<int>& open_edges : {std::vector<int>{}, std::vector<int>{1, 3}}) {
    const Scene scene = testing::green_scene(open_edges);
    const PreparedScene prepared = prepare_scene(scene, Image(96, 72));
    const MapError e = measure_map_error(prepared, testing::wavy_pose());
    EXPECT_LT(e.max_px, kTargetPx) << "median " << e.median_px;
    EXPECT_GT(e.samples, 500u);
  }
}

TEST(GreenRender, PartialCageExampleIsWithinTargetOnItsPoses) {
  SceneLoadResult r =
      load_scene_file(std::string(MORPHOX_SOURCE_DIR) + "/examples/03_green_partial/scene.yaml");
  ASSERT_TRUE(r.ok()) << (r.errors.empty() ? "" : format_diagnostic(r.errors.front()));
  const Scene& scene = r.scene;
  const PreparedScene prepared = prepare_scene(scene, Image(256, 256));
  for (double frame : {1.0, 6.0, 12.0, 18.0, 24.0}) {
    const MapError e = measure_map_error(prepared, prepared.timeline.pose_at(frame));
    EXPECT_LT(e.max_px, kTargetPx) << "frame " << frame << " median " << e.median_px;
    EXPECT_GT(e.samples, 1000u);
  }
}

}  // namespace
}  // namespace morphox
