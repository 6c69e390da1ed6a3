#include "renderer/preview/preview.h"

#include <gtest/gtest.h>

#include "core/parallel.h"
#include "renderer/overlay/overlay.h"
#include "renderer/preview/video_pipe.h"
#include "renderer/render/frame_renderer.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

PreparedScene spinning_square() {
  Scene scene = testing::make_scene({{8, 8}, {40, 8}, {40, 40}, {8, 40}}, Exterior::clear);
  Key rest;
  rest.frame = 1;
  Key turned;
  turned.frame = 9;
  turned.pose.operations.push_back({});
  turned.pose.operations[0].kind = PoseOperation::Kind::rotate;
  turned.pose.operations[0].degrees = 45;
  scene.timeline.keys = {rest, turned};
  scene.timeline.frames = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  return prepare_scene(scene, testing::pattern_image(48, 48));
}

TEST(Preview, FramesAreTheRenderScaledOverACheckerboard) {
  const PreparedScene prepared = spinning_square();
  PreviewLook look;
  look.scale = 2.0;
  const Image frame = preview_frame(prepared, 5, look);
  Image expected = resized(render_frame(prepared, 5), 2.0);
  put_over_checkerboard(expected, 8);
  EXPECT_EQ(frame.pixels, expected.pixels);
  look.overlay = PreviewOverlay::cage;
  look.onion = 2;
  look.last_frame = 9;
  EXPECT_NE(preview_frame(prepared, 5, look).pixels, expected.pixels);
}

TEST(Preview, FramesArriveInOrderAndMatchForAnyThreadCount) {
  const PreparedScene prepared = spinning_square();
  PreviewLook look;
  look.overlay = PreviewOverlay::mesh;
  const std::vector<int> frames = {9, 1, 5, 3};
  std::vector<std::vector<float>> serial, parallel;
  {
    ThreadLimit one(1);
    render_preview_frames(prepared, frames, look, [&](std::size_t i, Image&& image) {
      EXPECT_EQ(i, serial.size());
      serial.push_back({image.pixels.begin(), image.pixels.end()});
    });
  }
  render_preview_frames(prepared, frames, look, [&](std::size_t i, Image&& image) {
    EXPECT_EQ(i, parallel.size());
    parallel.push_back({image.pixels.begin(), image.pixels.end()});
  });
  EXPECT_EQ(serial, parallel);
}

TEST(Preview, EvenlySpacedKeepsTheEnds) {
  std::vector<int> frames;
  for (int f = 1; f <= 48; ++f) frames.push_back(f);
  const std::vector<int> picked = evenly_spaced(frames, 12);
  ASSERT_EQ(picked.size(), 12u);
  EXPECT_EQ(picked.front(), 1);
  EXPECT_EQ(picked.back(), 48);
  EXPECT_TRUE(std::is_sorted(picked.begin(), picked.end()));
  EXPECT_EQ(evenly_spaced({3, 4}, 12), (std::vector<int>{3, 4}));
}

TEST(Preview, ContactSheetLaysTilesInRows) {
  std::vector<Image> tiles(5, Image(10, 8));
  const Image sheet = contact_sheet(tiles, {1, 2, 3, 4, 5}, 2);
  EXPECT_EQ(sheet.width, 2 * 10 + 3 * 4);
  EXPECT_EQ(sheet.height, 3 * 8 + 4 * 4);
}

TEST(Preview, VideoPathsAndSrgbBytes) {
  EXPECT_TRUE(is_video_path("a/b.MP4"));
  EXPECT_TRUE(is_video_path("x.webm"));
  EXPECT_FALSE(is_video_path("x.gif"));
  EXPECT_FALSE(is_video_path("mp4"));
  Image image(2, 1);
  image.at(0, 0)[0] = 1.0f;
  image.at(1, 0)[1] = 0.214041144f;  // sRGB 0.5
  const std::string bytes = to_srgb8_rgb(image);
  ASSERT_EQ(bytes.size(), 6u);
  EXPECT_EQ(std::uint8_t(bytes[0]), 255);
  EXPECT_EQ(std::uint8_t(bytes[4]), 128);
}

}  // namespace
}  // namespace morphox
