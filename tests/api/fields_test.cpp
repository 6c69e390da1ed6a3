// Coordinate field images (include/morphox/fields.h): the grid holds CoordinateField's values at
// its pixel centres, over the source's size.
#include "morphox/fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "morphox/coordinates.h"
#include "morphox/load.h"

namespace morphox {
namespace {

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

TEST(ApiFields, TheGridSamplesTheScenesCoordinatesAtPixelCentres) {
  const Scene scene = load_scene(kStar);  // mean value, exterior clear, 512 × 512
  const CoordinateFieldGrid grid = sample_coordinate_fields(scene, 0.125);
  ASSERT_EQ(grid.width, 64);
  ASSERT_EQ(grid.height, 64);
  ASSERT_EQ(grid.field_count, scene.cage.size());
  const CoordinateField field({.method = scene.coordinates.method, .cage = scene.cage});
  std::vector<double> c(field.size());
  // The centre is inside the star; the corner outside it, undefined with exterior: clear.
  for (const auto& [x, y] : {std::pair{32, 32}, std::pair{0, 0}}) {
    const std::size_t pixel = std::size_t(y) * grid.width + x;
    const bool inside = x == 32;
    EXPECT_EQ(grid.defined[pixel], inside);
    if (!inside) continue;
    ASSERT_TRUE(field.evaluate({(x + 0.5) / 0.125, (y + 0.5) / 0.125}, c));
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_EQ(grid.values[pixel * grid.field_count + i], float(c[i])) << i;
    }
  }
  EXPECT_EQ(psi_colour_range(grid, 0.0), 0.0);  // no ψ for mean value
  EXPECT_EQ(psi_colour_range(grid, 3.0), 3.0);
  const Image one = coordinate_field_image(grid, scene.cage, 5);
  EXPECT_EQ(one.width(), 64);
  EXPECT_EQ(one.height(), 64);
  const Image sheet = coordinate_field_sheet(grid, scene.cage, 8);
  EXPECT_EQ(sheet.width(), 8 * 64 + 7 * 2);
  EXPECT_EQ(sheet.height(), 5 * 64 + 4 * 2);
}

TEST(ApiFields, AnUnreadableImageIsAnImageIoError) {
  Scene scene = load_scene(kStar);
  scene.image = "/nonexistent/star.png";
  EXPECT_THROW(sample_coordinate_fields(scene, 1.0), ImageIoError);
}

}  // namespace
}  // namespace morphox
