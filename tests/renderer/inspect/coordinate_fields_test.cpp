#include "renderer/inspect/coordinate_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/coordinates/green.h"
#include "renderer/image/colour_map.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

// A rectangle whose right edge (edge 1, (40, 8) → (40, 32)) is open.
Scene green_scene(std::vector<int> open_edges = {1}) {
  Scene scene = testing::make_scene({{8, 8}, {40, 8}, {40, 32}, {8, 32}}, Exterior::clear);
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.green.open_edges = std::move(open_edges);
  return scene;
}

TEST(CoordinateFields, GreenSamplerGivesPhiThenPsiOfThePartialCageMap) {
  const Scene scene = green_scene();
  const CoordinateSampler sampler(coordinate_spec_for(scene));
  ASSERT_EQ(sampler.size(), 8u);
  std::vector<Vec2> normals(4);
  green_edge_normals(scene.cage, normals);
  std::vector<double> c(8);
  // Inside, and beyond the open edge (the continuation): Σφ = 1 and the map reproduces η.
  for (const Vec2 eta : {Vec2{20, 15}, Vec2{39, 31}, Vec2{44, 20}}) {
    ASSERT_TRUE(sampler.evaluate(eta, c)) << eta.x;
    double sum = 0.0;
    Vec2 reproduced;
    for (int i = 0; i < 4; ++i) {
      sum += c[i];
      reproduced += c[i] * scene.cage[i] + c[4 + i] * normals[i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << eta.x;
    EXPECT_LT(length(reproduced - eta), 1e-10) << eta.x;
  }
  // Outside and beyond no open edge: undefined, zeros (renders are transparent there).
  c.assign(8, 5.0);
  EXPECT_FALSE(sampler.evaluate({4, 20}, c));
  for (double v : c) EXPECT_EQ(v, 0.0);
  // Closing the edge makes the region beyond it undefined too.
  EXPECT_FALSE(CoordinateSampler(coordinate_spec_for(green_scene({}))).evaluate({44, 20}, c));
}

TEST(CoordinateFields, GreenGridImagesAndSheet) {
  const Scene scene = green_scene();
  const CoordinateFieldGrid grid =
      sample_coordinate_fields(resolve_render_settings(scene, {48, 40}, ""), 1.0);
  ASSERT_EQ(grid.field_count, 8u);
  ASSERT_EQ(grid.values.size(), 48u * 40u * 8u);
  const double range = max_abs_psi(grid);
  ASSERT_GT(range, 0.0);
  // Pixel (20, 20) samples (20.5, 20.5): ψ_0 in the diverging map over ±range.
  std::vector<double> c(8);
  ASSERT_TRUE(CoordinateSampler(coordinate_spec_for(scene)).evaluate({20.5, 20.5}, c));
  const Image psi0 = coordinate_field_image(grid, scene.cage, 4);
  const std::array<float, 3> want = blue_white_red(c[4] / range);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(psi0.at(20, 20)[k], want[k], 1e-5f);
  // A fixed range changes the colour; φ uses viridis.
  const Image fixed = coordinate_field_image(grid, scene.cage, 4, 2 * range);
  EXPECT_NE(fixed.at(20, 20)[0], psi0.at(20, 20)[0]);
  const Image phi2 = coordinate_field_image(grid, scene.cage, 2);
  EXPECT_NEAR(phi2.at(20, 20)[1], viridis(c[2])[1], 1e-5f);
  EXPECT_EQ(phi2.at(2, 20)[3], 0.0f);   // outside, beyond no open edge
  EXPECT_EQ(phi2.at(45, 20)[3], 1.0f);  // beyond the open edge
  EXPECT_THROW(coordinate_field_image(grid, scene.cage, 8), std::invalid_argument);
  // Sheet: 2 columns; φ in rows 0–1, ψ in rows 2–3.
  const Image sheet = coordinate_field_sheet(grid, scene.cage, 2);
  ASSERT_EQ(sheet.width(), 2 * 48 + 2);
  ASSERT_EQ(sheet.height(), 4 * 40 + 3 * 2);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(sheet.at(20, 2 * 42 + 20)[k], psi0.at(20, 20)[k]);  // ψ_0: row 2, column 0
    EXPECT_EQ(sheet.at(20, 42 + 20)[k], phi2.at(20, 20)[k]);      // φ_2: row 1, column 0
  }
}

TEST(CoordinateFields, BlueWhiteRedIsSymmetricAboutWhite) {
  const auto white = blue_white_red(0.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], srgb_to_linear(247.0f / 255.0f), 1e-6f);
  const auto blue = blue_white_red(-1.0), red = blue_white_red(1.0);
  EXPECT_GT(blue[2], blue[0]);
  EXPECT_GT(red[0], red[2]);
  EXPECT_EQ(blue_white_red(-7.0), blue);  // clamped
  EXPECT_EQ(blue_white_red(std::nan("")), white);
  // Lightness falls off equally on both sides (the map is diverging, not sequential).
  auto luminance = [](const std::array<float, 3>& c) {
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  };
  for (double t : {0.2, 0.5, 0.8}) {
    EXPECT_LT(luminance(blue_white_red(t)), luminance(white));
    EXPECT_LT(luminance(blue_white_red(-t)), luminance(white));
    EXPECT_LT(luminance(blue_white_red(t + 0.1)), luminance(blue_white_red(t)));
  }
}

}  // namespace
}  // namespace morphox
