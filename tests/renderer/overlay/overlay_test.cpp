#include "renderer/overlay/overlay.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace morphox {
namespace {

TEST(Overlay, CheckerboardMakesEveryPixelOpaqueAndKeepsOpaqueOnes) {
  Image image(16, 16);
  image.at(3, 3)[0] = 1.0f, image.at(3, 3)[3] = 1.0f;
  put_over_checkerboard(image, 4);
  for (std::size_t i = 3; i < image.pixels().size(); i += 4) EXPECT_EQ(image.pixels()[i], 1.0f);
  EXPECT_EQ(image.at(3, 3)[0], 1.0f);
  EXPECT_EQ(image.at(3, 3)[1], 0.0f);
  EXPECT_NE(image.at(0, 0)[0], image.at(4, 0)[0]);  // neighbouring squares differ
}

TEST(Overlay, ResizeAveragesAreasAndCopiesOnWholeEnlargements) {
  const Image source = testing::pattern_image(8, 6);
  const Image big = resized(source, 3.0);
  ASSERT_EQ(big.width(), 24);
  ASSERT_EQ(big.height(), 18);
  for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(big.at(7, 16)[c], source.at(2, 5)[c]);
  const Image half = resized(source, 0.5);
  ASSERT_EQ(half.width(), 4);
  ASSERT_EQ(half.height(), 3);
  const float mean =
      (source.at(2, 2)[3] + source.at(3, 2)[3] + source.at(2, 3)[3] + source.at(3, 3)[3]) / 4;
  EXPECT_NEAR(half.at(1, 1)[3], mean, 1e-6);
}

TEST(Overlay, LinesDotsAndLabelsCoverWhereTheySay) {
  Image image(40, 20);
  draw_line(image, {2, 10}, {38, 10}, 2.0, {1, 0, 0, 1});
  EXPECT_FLOAT_EQ(image.at(20, 9)[0], 1.0f);
  EXPECT_FLOAT_EQ(image.at(20, 2)[3], 0.0f);
  draw_dot(image, {5, 5}, 2.0, {0, 1, 0, 1});
  EXPECT_FLOAT_EQ(image.at(4, 4)[1], 1.0f);
  EXPECT_FLOAT_EQ(image.at(10, 4)[1], 0.0f);
  Image label(30, 10);
  const auto [w, h] = label_size("12", 1);
  EXPECT_EQ(w, 9);
  EXPECT_EQ(h, 7);
  draw_label(label, 0, 0, "12", 1, {1, 1, 1, 1}, {0, 0, 0, 1});
  EXPECT_FLOAT_EQ(label.at(0, 0)[3], 1.0f);  // the box
  EXPECT_FLOAT_EQ(label.at(2, 1)[0], 1.0f);  // the top of '1'
  EXPECT_FLOAT_EQ(label.at(1, 1)[0], 0.0f);
  EXPECT_FLOAT_EQ(label.at(12, 1)[3], 0.0f);  // beyond the box
}

}  // namespace
}  // namespace morphox
