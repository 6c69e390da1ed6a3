#include "renderer/raster/ewa.h"

#include <gtest/gtest.h>

#include <cmath>

#include "renderer/raster/mip_pyramid.h"
#include "renderer/raster/sampling.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

Image constant_image(int width, int height, Rgba value) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) store_rgba(value, image.at(x, y));
  }
  return image;
}

struct Jacobian {
  double xx, xy, yx, yy;
};

// Identity, magnified, squashed 8× along x, squashed and sheared, rotated anisotropic, and
// squashed far past the anisotropy and texel limits.
const Jacobian kJacobians[] = {{1, 0, 0, 1},    {0.25, 0, 0, 0.3},     {8, 0, 0, 1},
                               {8, 3, 0, 1},    {3.2, -4.1, 0.9, 0.7}, {40, 0, 0, 40},
                               {200, 0, 0, 0.5}};

TEST(MipPyramid, LevelsHalveWithRoundingUpAndAverageExistingParents) {
  const Image source = testing::pattern_image(13, 6);
  const MipPyramid pyramid = build_mip_pyramid(source);
  ASSERT_EQ(pyramid.level_count(), 5);  // 13×6, 7×3, 4×2, 2×1, 1×1
  EXPECT_EQ(pyramid.level(source, 1).width(), 7);
  EXPECT_EQ(pyramid.level(source, 1).height(), 3);
  EXPECT_EQ(pyramid.level(source, 4).width(), 1);
  EXPECT_EQ(pyramid.level(source, 4).height(), 1);
  const Image& one = pyramid.level(source, 1);
  for (int c = 0; c < 4; ++c) {
    const float mean =
        0.25f * (source.at(2, 2)[c] + source.at(3, 2)[c] + source.at(2, 3)[c] + source.at(3, 3)[c]);
    EXPECT_NEAR(one.at(1, 1)[c], mean, 1e-6);
    // The last column of an odd-width level averages the two parents that exist.
    EXPECT_NEAR(one.at(6, 0)[c], 0.5f * (source.at(12, 0)[c] + source.at(12, 1)[c]), 1e-6);
  }
}

// Every filter reproduces a constant image: exactly (bit for bit) for nearest, bilinear and
// bicubic (the clamp to the 2 × 2 neighbourhood makes it exact), within 1e-6 for ewa (a
// normalised float sum of up to ~kEwaMaxTexels weights), for any footprint, at points at least
// half a texel inside the image.
TEST(Filters, EveryFilterReproducesAConstantImage) {
  const Rgba value = {0.3f, 0.45f, 0.6f, 0.75f};
  const Image image = constant_image(64, 48, value);
  const MipPyramid pyramid = build_mip_pyramid(image);
  for (double x = 0.5; x <= 63.5; x += 1.37) {
    for (double y = 0.5; y <= 47.5; y += 1.91) {
      float out[4];
      for (Filter filter : {Filter::nearest, Filter::bilinear, Filter::bicubic}) {
        sample(image, filter, {x, y}, out);
        for (int c = 0; c < 4; ++c)
          ASSERT_EQ(out[c], value[c]) << int(filter) << " " << x << "," << y;
      }
      for (const Jacobian& j : kJacobians) {
        const EwaFootprint f = ewa_footprint(j.xx, j.xy, j.yx, j.yy, pyramid.level_count());
        const Rgba r = ewa_rgba(image, pyramid, f, {x, y});
        for (int c = 0; c < 4; ++c)
          ASSERT_NEAR(r[c], value[c], 1e-6) << j.xx << " " << x << "," << y;
      }
    }
  }
}

TEST(Filters, BicubicIsExactAtTexelCentresAndStaysInsideTheNeighbourRange) {
  const Image image = testing::pattern_image(16, 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) {
      const Rgba r = bicubic_rgba(image, {x + 0.5, y + 0.5});
      for (int c = 0; c < 4; ++c) ASSERT_EQ(r[c], image.at(x, y)[c]);
    }
  }
  // A hard premultiplied edge (opaque white next to transparent): no overshoot, no dark fringe,
  // colour never above alpha.
  Image edge(8, 4);
  for (int y = 0; y < 4; ++y) {
    for (int x = 4; x < 8; ++x) store_rgba(Rgba{1, 1, 1, 1}, edge.at(x, y));
  }
  for (double x = 0.5; x < 8.0; x += 0.1) {
    const Rgba r = bicubic_rgba(edge, {x, 2.0});
    EXPECT_GE(r[3], 0.0f);
    EXPECT_LE(r[3], 1.0f);
    EXPECT_LE(r[0], r[3]);
    EXPECT_NEAR(r[0], r[3], 1e-6);  // straight colour stays white: no fringe
  }
}

TEST(Filters, EwaFootprintPicksTheLevelFromTheMinorAxisAndBoundsTheCost) {
  const int levels = 10;
  EXPECT_EQ(ewa_footprint(1, 0, 0, 1, levels).level, 0);
  EXPECT_EQ(ewa_footprint(1, 0, 0, 1, levels).blend, 0.0f);
  EXPECT_EQ(ewa_footprint(0.2, 0, 0, 0.2, levels).level, 0);  // magnification: level 0
  // Squashed 8× in x only: the minor axis is 1 texel, so level 0 (anisotropic filtering).
  EXPECT_EQ(ewa_footprint(8, 0, 0, 1, levels).level, 0);
  // Squashed 8× both ways: level 3.
  const EwaFootprint iso = ewa_footprint(8, 0, 0, 8, levels);
  EXPECT_EQ(iso.level, 3);
  EXPECT_NEAR(iso.blend, 0.0f, 1e-6);
  // 200 : 0.5 is clamped to anisotropy 16, and the ellipse stays within the texel budget.
  const EwaFootprint thin = ewa_footprint(200, 0, 0, 0.5, levels);
  const double det = double(thin.fine.a) * thin.fine.c - 0.25 * double(thin.fine.b) * thin.fine.b;
  EXPECT_LE(3.14159265 / std::sqrt(det), kEwaMaxTexels);
  EXPECT_GE(thin.level, 3);
  // The top level is never exceeded.
  EXPECT_LE(ewa_footprint(1e6, 0, 0, 1e6, levels).level, levels - 1);
  EXPECT_EQ(ewa_footprint(std::nan(""), 0, 0, 1, levels).level, 0);
}

TEST(Filters, EwaFadesToTransparentBeyondTheImageLikeBilinear) {
  const Image image = constant_image(16, 16, Rgba{1, 1, 1, 1});
  const MipPyramid pyramid = build_mip_pyramid(image);
  const EwaFootprint f = ewa_footprint(1, 0, 0, 1, pyramid.level_count());
  for (double x : {-0.6, -0.25, 0.0, 0.25, 0.5, 8.0, 15.75, 16.0, 16.6}) {
    const Rgba e = ewa_rgba(image, pyramid, f, {x, 8.0});
    const Rgba b = bilinear_rgba(image, {x, 8.0});
    EXPECT_NEAR(e[3], b[3], 1e-6) << x;
  }
}

}  // namespace
}  // namespace morphox
