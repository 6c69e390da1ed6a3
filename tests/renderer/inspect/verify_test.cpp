// verify_frame: the st pass of a good render is within a tenth of a pixel of the exact map, and
// a wrong table or a too coarse mesh is caught.

#include "renderer/inspect/verify.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "scene/scene_io.h"

namespace morphox {
namespace {

Scene load_example(const std::string& name) {
  SceneLoadResult r =
      load_scene_file(std::string(MORPHOX_SOURCE_DIR) + "/examples/" + name + "/scene.yaml");
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : format_diagnostic(r.errors.front()));
  return r.scene;
}

TEST(VerifyFrame, ExampleIsWithinATenthOfAPixel) {
  const Scene scene = load_example("01_star_to_circle");
  const PreparedScene prepared = prepare_scene(scene, Image(512, 512));
  const FrameVerification v = verify_frame(prepared, 24);
  EXPECT_GT(v.pixels, 10000u);
  EXPECT_LT(v.max_px, 0.1);
  EXPECT_LE(v.median_px, v.max_px);
  EXPECT_GT(v.max_px, 0.0);  // a piecewise-linear render is not exact
}

TEST(VerifyFrame, AWrongTableGivesALargeError) {
  const Scene scene = load_example("01_star_to_circle");
  PreparedScene prepared = prepare_scene(scene, Image(512, 512));
  // Each mesh vertex takes the next vertex's row (its coordinates, or its maps of the pose
  // basis): the deformed mesh no longer follows the exact map.
  CoordinateTable& table = prepared.table;
  std::vector<float>& rows = table.basis ? table.basis_maps : table.phi;
  const std::size_t row = rows.size() / table.point_count;
  ASSERT_GT(row, 0u);
  std::rotate(rows.begin(), rows.begin() + std::ptrdiff_t(row), rows.end());
  const FrameVerification v = verify_frame(prepared, 24);
  EXPECT_GT(v.pixels, 1000u);
  EXPECT_GT(v.max_px, 10.0);
  // The table is applied to the displacements (coordinate_table.h), so a wrong row errs by the
  // motion, not the position: still far above the 0.1 px target.
  EXPECT_GT(v.median_px, 0.3);
}

TEST(VerifyFrame, ACoarseMeshIsWorseThanTheDefault) {
  const Scene scene = load_example("01_star_to_circle");
  Scene coarse = scene;
  coarse.coordinates.mesh.spacing = 400;
  coarse.coordinates.mesh.tolerance = 10;
  coarse.coordinates.mesh.map_tolerance = 100;
  const FrameVerification fine = verify_frame(prepare_scene(scene, Image(512, 512)), 24);
  const FrameVerification rough = verify_frame(prepare_scene(coarse, Image(512, 512)), 24);
  EXPECT_GT(rough.max_px, 0.1);
  EXPECT_GT(rough.max_px, 10 * fine.max_px);
}

TEST(VerifyFrame, GreenPartialCageChecksOnlyWhereTheMapIsDefined) {
  Scene scene = load_example("01_star_to_circle");
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.exterior = Exterior::clear;
  scene.coordinates.green.open_edges = {0};
  const PreparedScene prepared = prepare_scene(scene, Image(512, 512));
  const FrameVerification v = verify_frame(prepared, 24);
  EXPECT_GT(v.pixels, 10000u);
  EXPECT_LT(v.max_px, 0.1);
}

}  // namespace
}  // namespace morphox
