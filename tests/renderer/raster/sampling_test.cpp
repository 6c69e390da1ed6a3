#include "renderer/raster/sampling.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace morphox {
namespace {

TEST(Sampling, NearestPicksTheTexelContainingThePoint) {
  const Image image = testing::pattern_image(8, 6);
  float out[4];
  sample_nearest(image, {3.0, 2.999}, out);
  EXPECT_EQ(out[0], image.at(3, 2)[0]);
  sample_nearest(image, {7.999, 5.5}, out);
  EXPECT_EQ(out[3], image.at(7, 5)[3]);
  for (Vec2 outside : {Vec2{-0.001, 1}, Vec2{8.0, 1}, Vec2{1, 6.0}, Vec2{std::nan(""), 1}}) {
    sample_nearest(image, outside, out);
    EXPECT_EQ(out[3], 0.0f);
  }
}

TEST(Sampling, BilinearIsExactAtTexelCentresAndAveragesBetween) {
  const Image image = testing::pattern_image(8, 6);
  float out[4];
  sample_bilinear(image, {2.5, 3.5}, out);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c], image.at(2, 3)[c]);
  sample_bilinear(image, {3.0, 4.0}, out);  // the corner shared by four texels
  for (int c = 0; c < 4; ++c) {
    const float mean =
        0.25f * (image.at(2, 3)[c] + image.at(3, 3)[c] + image.at(2, 4)[c] + image.at(3, 4)[c]);
    EXPECT_NEAR(out[c], mean, 1e-6);
  }
}

TEST(Sampling, BilinearReproducesAConstantImageAndFadesToTransparentOutside) {
  Image image(5, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = 0.5f;
  float out[4];
  for (double x = 0.5; x <= 4.5; x += 0.37) {
    for (double y = 0.5; y <= 3.5; y += 0.29) {
      sample_bilinear(image, {x, y}, out);
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(out[c], 0.5f, 1e-7) << x << "," << y;
    }
  }
  sample_bilinear(image, {0.0, 2.0}, out);  // half a texel outside the left edge
  EXPECT_NEAR(out[3], 0.25f, 1e-7);
  sample_bilinear(image, {-0.5, 2.0}, out);
  EXPECT_EQ(out[3], 0.0f);
}

}  // namespace
}  // namespace morphox
