// read_image / write_frame / is_writable_image_path (include/morphox/image_file.h).
#include "morphox/image_file.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/test_support.h"

namespace morphox {
namespace {

TEST(ApiImageFile, WritableExtensionsInAnyCase) {
  for (const char* path : {"f.png", "a/b.EXR", "f.tif", "f.tiff", "f.jpg", "f.JPEG"}) {
    EXPECT_TRUE(is_writable_image_path(path)) << path;
  }
  for (const char* path : {"f.gif", "f.bmp", "png", "f.png.txt", ""}) {
    EXPECT_FALSE(is_writable_image_path(path)) << path;
  }
}

TEST(ApiImageFile, AFloatExrReadsBackExactly) {
  const testing::TempDir dir;
  const Image image = testing::pattern_image(9, 7);
  write_frame(image, dir.file("f.exr"), {.depth = OutputDepth::float32});
  const Image back = read_image(dir.file("f.exr"));
  ASSERT_EQ(back.width(), 9);
  ASSERT_EQ(back.height(), 7);
  EXPECT_TRUE(std::ranges::equal(back.pixels(), image.pixels()));
}

}  // namespace
}  // namespace morphox
