#include "renderer/render/sequence.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

Scene moving_scene() {
  Scene scene = testing::make_scene({{4, 4}, {28, 6}, {26, 26}, {6, 22}}, Exterior::clear);
  Key first, last;
  first.frame = 1;
  last.frame = 4;
  last.pose.base = PoseSpec::Base::vertices;
  last.pose.vertices = {{2, 6}, {30, 2}, {24, 30}, {8, 20}};
  scene.timeline.keys = {first, last};
  scene.timeline.frames = {1, 2, 3, 4};
  return scene;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Sequence, WritesEveryFrameAndNoTempFiles) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  SequenceOptions options;
  options.frames = scene.timeline.frames;
  options.output_pattern = dir.file("sub/f.####.png");
  const SequenceReport report = render_sequence(prepared, options);
  EXPECT_EQ(report.rendered, 4);
  EXPECT_EQ(files_in(dir.path() / "sub"),
            (std::vector<std::string>{"f.0001.png", "f.0002.png", "f.0003.png", "f.0004.png"}));
}

TEST(Sequence, OutputBytesDoNotDependOnThreadsOrFrameOrder) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  for (const char* ext : {"png", "exr"}) {
    SequenceOptions a, b;
    a.frames = {1, 2, 3, 4};
    a.output_pattern = dir.file(std::string("a.#.") + ext);
    b.frames = {4, 2, 3, 1};
    b.output_pattern = dir.file(std::string("b.#.") + ext);
    {
      ThreadLimit limit(1);
      render_sequence(prepared, a);
    }
    {
      ThreadLimit limit(2);
      render_sequence(prepared, b);
    }
    for (int f = 1; f <= 4; ++f) {
      const std::string s = std::to_string(f);
      EXPECT_EQ(read_bytes(dir.file("a." + s + "." + ext)),
                read_bytes(dir.file("b." + s + "." + ext)))
          << ext << " frame " << f;
    }
  }
}

TEST(Sequence, RefusesToOverwriteUnlessAsked) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  SequenceOptions options;
  options.frames = {1, 2};
  options.output_pattern = dir.file("f.####.png");
  render_sequence(prepared, options);
  EXPECT_THROW(render_sequence(prepared, options), std::runtime_error);
  EXPECT_THROW(render_sequence(prepared, options), ExistingOutputsError);
  options.existing = ExistingFiles::overwrite;
  EXPECT_EQ(render_sequence(prepared, options).rendered, 2);
}

TEST(Sequence, SkipExistingRendersOnlyMissingFrames) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  SequenceOptions options;
  options.frames = {2};
  options.output_pattern = dir.file("f.####.png");
  render_sequence(prepared, options);
  options.frames = {1, 2, 3};
  options.existing = ExistingFiles::skip;
  const SequenceReport report = render_sequence(prepared, options);
  EXPECT_EQ(report.rendered, 2);
  EXPECT_EQ(report.skipped, 1);
}

TEST(Sequence, CancelledRenderLeavesNoFiles) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  std::atomic<bool> cancel{true};
  SequenceOptions options;
  options.frames = {1, 2, 3, 4};
  options.output_pattern = dir.file("f.####.png");
  options.cancel = &cancel;
  const SequenceReport report = render_sequence(prepared, options);
  EXPECT_TRUE(report.cancelled);
  EXPECT_EQ(report.rendered, 0);
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(Sequence, PngIsSrgbAndExrIsLinearPremultiplied) {
  TempDir dir;
  Image image(2, 1);
  const float linear_half[4] = {0.5f * 0.214041f, 0.5f * 0.214041f, 0.5f * 0.214041f, 0.5f};
  std::copy(linear_half, linear_half + 4, image.at(0, 0));
  const float opaque[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  std::copy(opaque, opaque + 4, image.at(1, 0));
  write_frame(dir.file("p.png"), image, {});
  write_frame(dir.file("p.exr"), image, {OutputDepth::float32, {24, 1}});
  const Image png = read_source_image(dir.file("p.png"));
  const Image exr = read_source_image(dir.file("p.exr"));
  // Linear 0.214 is sRGB 0.5 (8-bit 128): round trip through 8 bits stays within 1/255.
  EXPECT_NEAR(png.at(0, 0)[0], linear_half[0], 2e-3);
  EXPECT_NEAR(png.at(0, 0)[3], 0.5f, 1.0f / 255);
  EXPECT_EQ(exr.at(0, 0)[0], linear_half[0]);
  EXPECT_EQ(exr.at(1, 0)[0], 1.0f);
}

}  // namespace
}  // namespace morphox
