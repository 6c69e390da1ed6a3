#include "renderer/raster/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
  for (std::size_t i = 0; i < image.pixels().size(); ++i) image.pixels()[i] = 0.5f;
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

// The fast interior path and the border path must agree where both apply, and positions the
// fast path rejects (NaN, infinities, far outside, just outside) must take the border path.
TEST(Sampling, BilinearFastPathAgreesWithTheBorderFormula) {
  const Image image = testing::pattern_image(9, 7);
  auto reference = [&](Vec2 p, int c) {
    // Σ weight · texel over the 2 × 2 texel centres around p, missing texels transparent.
    const double u = p.x - 0.5, v = p.y - 0.5;
    const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
    const double tx = u - x0, ty = v - y0;
    double sum = 0.0;
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const int x = x0 + dx, y = y0 + dy;
        if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) continue;
        sum += (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * image.at(x, y)[c];
      }
    }
    return sum;
  };
  float out[4];
  for (double x = -1.2; x <= 10.2; x += 0.173) {
    for (double y = -1.2; y <= 8.2; y += 0.191) {
      sample_bilinear(image, {x, y}, out);
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(out[c], reference({x, y}, c), 1e-6) << x << "," << y;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (Vec2 p : {Vec2{std::nan(""), 2.0}, Vec2{2.0, std::nan("")}, Vec2{inf, 2.0}, Vec2{-inf, 2.0},
                 Vec2{2.0, 1e300}, Vec2{-3e9, 2.0}, Vec2{4e9, 4e9}}) {
    sample_bilinear(image, p, out);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c], 0.0f) << p.x << "," << p.y;
  }
}

// Every position of a box that interior() accepts gives the same bits through inside() as
// through the full sampler; boxes that reach the fade or the image's edge are refused.
TEST(Sampling, BilinearInsideMatchesTheSamplerOnInteriorBoxes) {
  const Image image = testing::pattern_image(9, 7);
  const BilinearSampler sampler(image);
  int accepted = 0, refused = 0;
  for (double x0 = -1.0; x0 <= 9.5; x0 += 0.37) {
    for (double y0 = -1.0; y0 <= 7.5; y0 += 0.41) {
      const SourceBox box{{x0, y0}, {x0 + 1.3, y0 + 0.9}};
      const bool inside =
          box.low.x > 0.5 && box.low.y > 0.5 && box.high.x < 8.5 && box.high.y < 6.5;
      if (!sampler.interior(box)) {
        ++refused;
        continue;
      }
      ++accepted;
      ASSERT_TRUE(inside) << x0 << "," << y0;  // never a box the fast path cannot take
      for (double u = box.low.x; u <= box.high.x; u += 0.13) {
        for (double v = box.low.y; v <= box.high.y; v += 0.11) {
          const Rgba a = sampler({u, v}), b = sampler.inside({u, v});
          for (int c = 0; c < 4; ++c) ASSERT_EQ(a[c], b[c]) << u << "," << v;
        }
      }
    }
  }
  EXPECT_GT(accepted, 20);
  EXPECT_GT(refused, 20);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(sampler.interior(SourceBox{{nan, 2.0}, {3.0, 3.0}}));
}

}  // namespace
}  // namespace morphox
