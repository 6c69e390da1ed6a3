// Previews (include/morphox/preview.h): the file the extension asks for, at the size that fits,
// its frames reported in order; cancelling or bad settings leave no file.
#include "morphox/preview.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/image_file.h"
#include "morphox/load.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

TEST(ApiPreview, TheExtensionPicksTheKind) {
  EXPECT_EQ(preview_kind("a/sheet.PNG"), PreviewKind::sheet);
  EXPECT_EQ(preview_kind("sheet.jpeg"), PreviewKind::sheet);
  EXPECT_EQ(preview_kind("loop.gif"), PreviewKind::gif);
  EXPECT_EQ(preview_kind("clip.webm"), PreviewKind::video);
  EXPECT_FALSE(preview_kind("frames.exr"));
  EXPECT_FALSE(preview_kind("gif"));
  EXPECT_EQ(evenly_spaced({1, 2, 3, 4, 5, 6, 7}, 3), (std::vector<int>{1, 4, 7}));
}

TEST(ApiPreview, ASheetOfTilesThatFit) {
  const testing::TempDir dir;
  const Shot shot = prepare(load_scene(kStar));  // a 512 × 512 canvas
  std::vector<int> reported;
  PreviewSettings settings;
  settings.overlay = PreviewOverlay::cage;
  settings.on_frame_done = [&](const FrameDone& f) {
    reported.push_back(f.frame);
    EXPECT_EQ(f.done, int(reported.size()));
    EXPECT_EQ(f.total, 4);
  };
  const PreviewReport report = write_preview(shot, {1, 16, 32, 48}, dir.file("s.png"), settings);
  EXPECT_FALSE(report.cancelled);
  EXPECT_EQ(report.frames, 4);
  // Four tiles across 1280 px with 4 px gaps: (1280 − 20) / 4 = 315 px each.
  EXPECT_EQ(report.width, 315);
  EXPECT_EQ(report.height, 315);
  EXPECT_EQ(reported, (std::vector<int>{1, 16, 32, 48}));
  const Image sheet = read_image(dir.file("s.png"));
  EXPECT_EQ(sheet.width(), 4 * 315 + 5 * 4);
  EXPECT_EQ(sheet.height(), 315 + 2 * 4);
  // A GIF of frames at a given scale.
  settings.scale = 0.25;
  settings.on_frame_done = nullptr;
  const PreviewReport gif = write_preview(shot, {1, 2, 3}, dir.file("loop.gif"), settings);
  EXPECT_EQ(gif.width, 128);
  EXPECT_TRUE(std::filesystem::exists(dir.file("loop.gif")));
}

TEST(ApiPreview, CancelledOrBadSettingsLeaveNoFile) {
  const testing::TempDir dir;
  const Shot shot = prepare(load_scene(kStar));
  const std::atomic<bool> cancel{true};
  PreviewSettings settings;
  settings.scale = 0.1;
  settings.cancel = &cancel;
  for (const char* name : {"s.png", "loop.gif"}) {
    EXPECT_TRUE(write_preview(shot, {1, 2}, dir.file(name), settings).cancelled) << name;
  }
  settings.cancel = nullptr;
  EXPECT_THROW(write_preview(shot, {1}, dir.file("f.exr"), settings), std::invalid_argument);
  EXPECT_THROW(write_preview(shot, {}, dir.file("s.png"), settings), std::invalid_argument);
  settings.onion = -1;
  EXPECT_THROW(write_preview(shot, {1}, dir.file("s.png"), settings), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(ApiPreview, TheCageOverItsImageEnlargedAndOpaque) {
  const Image small = testing::pattern_image(64, 48);
  const Image drawn = cage_preview(small, testing::arrow_cage());
  ASSERT_EQ(drawn.width(), 12 * 64);  // ⌊768 / 64⌋ = 12
  ASSERT_EQ(drawn.height(), 12 * 48);
  for (int y = 0; y < drawn.height(); y += 7) {
    for (int x = 0; x < drawn.width(); x += 7) ASSERT_EQ(drawn.at(x, y)[3], 1.0f) << x << " " << y;
  }
  // The cage is drawn: the yellow of its lines is somewhere on the first edge.
  const Vec2 mid = 6.0 * (testing::arrow_cage()[0] + testing::arrow_cage()[1]);
  const float* p = drawn.at(int(mid.x), int(mid.y));
  EXPECT_GT(p[0], p[2]);
  EXPECT_GT(p[1], p[2]);
}

}  // namespace
}  // namespace morphox
