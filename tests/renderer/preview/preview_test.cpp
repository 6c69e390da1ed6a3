#include "renderer/preview/preview.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <vector>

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
  const Image frame = preview_frame(preview_subject(prepared), 5, look);
  Image expected = resized(render_frame(prepared, 5), 2.0);
  put_over_checkerboard(expected, 8);
  EXPECT_TRUE(std::ranges::equal(frame.pixels(), expected.pixels()));
  look.overlay = PreviewOverlay::cage;
  look.onion = 2;
  look.last_frame = 9;
  EXPECT_FALSE(std::ranges::equal(preview_frame(preview_subject(prepared), 5, look).pixels(), expected.pixels()));
}

// The preview pixel nearest `p` (canvas px).
const float* pixel_at(const Image& image, Vec2 p, double scale) {
  return image.at(int(p.x * scale), int(p.y * scale));
}

TEST(Preview, CageOverlayFollowsTheFramesCageAndOnionSkinsStayInRange) {
  const PreparedScene prepared = spinning_square();
  PreviewLook look;
  look.scale = 2.0;
  look.overlay = PreviewOverlay::cage;
  const Image frame = preview_frame(preview_subject(prepared), 5, look);
  PreviewLook plain;
  plain.scale = 2.0;
  const Image bare = preview_frame(preview_subject(prepared), 5, plain);
  const std::vector<Vec2> cage = prepared.timeline.pose_at(5);
  const std::vector<Vec2> rest = prepared.timeline.pose_at(1);
  for (std::size_t i = 0; i < cage.size(); ++i) {
    // On the frame's (turned) cage: the overlay's yellow (0.9, 0.75, 0.05).
    const float* on = pixel_at(frame, (cage[i] + cage[(i + 1) % cage.size()]) * 0.5, 2.0);
    EXPECT_NEAR(on[0], 0.9f, 0.15f) << "edge " << i;
    EXPECT_NEAR(on[2], 0.05f, 0.15f) << "edge " << i;
    // The rest cage's corners are ≈ 6 px off the turned cage: the frame is untouched there.
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(pixel_at(frame, rest[i], 2.0)[c], pixel_at(bare, rest[i], 2.0)[c])
          << "rest corner " << i;
    }
  }
  // Onion skins come only from the previewed range: none when it is frame 2 alone, frame 1's
  // outline when it starts at 1.
  PreviewLook onion;
  onion.scale = 2.0;
  onion.onion = 2;
  onion.first_frame = 2;
  onion.last_frame = 2;
  EXPECT_TRUE(std::ranges::equal(preview_frame(preview_subject(prepared), 2, onion).pixels(), preview_frame(preview_subject(prepared), 2, plain).pixels()));
  onion.first_frame = 1;
  EXPECT_FALSE(std::ranges::equal(preview_frame(preview_subject(prepared), 2, onion).pixels(), preview_frame(preview_subject(prepared), 2, plain).pixels()));
}

TEST(Preview, FramesArriveInOrderAndMatchForAnyThreadCount) {
  const PreparedScene prepared = spinning_square();
  PreviewLook look;
  look.overlay = PreviewOverlay::mesh;
  const std::vector<int> frames = {9, 1, 5, 3};
  std::vector<std::vector<float>> serial, parallel;
  {
    ThreadLimit one(1);
    render_preview_frames(preview_subject(prepared), frames, look, [&](std::size_t i, Image&& image) {
      EXPECT_EQ(i, serial.size());
      serial.push_back({image.pixels().begin(), image.pixels().end()});
    });
  }
  render_preview_frames(preview_subject(prepared), frames, look, [&](std::size_t i, Image&& image) {
    EXPECT_EQ(i, parallel.size());
    parallel.push_back({image.pixels().begin(), image.pixels().end()});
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
  EXPECT_EQ(sheet.width(), 2 * 10 + 3 * 4);
  EXPECT_EQ(sheet.height(), 3 * 8 + 4 * 4);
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
