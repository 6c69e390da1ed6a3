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
  SequenceJob options;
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
    SequenceJob a, b;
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
  SequenceJob options;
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
  SequenceJob options;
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
  SequenceJob options;
  options.frames = {1, 2, 3, 4};
  options.output_pattern = dir.file("f.####.png");
  options.cancel = &cancel;
  const SequenceReport report = render_sequence(prepared, options);
  EXPECT_TRUE(report.cancelled);
  EXPECT_EQ(report.rendered, 0);
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(Sequence, EncoderThreadsForShareIdleThreads) {
  EXPECT_EQ(encoder_threads_for(2, 3, 2), 1);  // frames still unstarted: every thread has one
  EXPECT_EQ(encoder_threads_for(8, 1, 7), 1);
  EXPECT_EQ(encoder_threads_for(2, 0, 1), 2);  // a single frame, or the last of a chunk
  EXPECT_EQ(encoder_threads_for(2, 0, 2), 1);
  EXPECT_EQ(encoder_threads_for(8, 0, 3), 2);  // the tail: an equal share
  EXPECT_EQ(encoder_threads_for(8, 0, 9), 1);  // more frames in flight than threads
  EXPECT_EQ(encoder_threads_for(1, 0, 1), 1);
  EXPECT_EQ(encoder_threads_for(4, 0, 0), 4);
}

TEST(Sequence, EncoderThreadsDoNotChangeAByte) {
  TempDir dir;
  const Image image = testing::pattern_image(640, 360);  // many EXR zip blocks of 16 rows
  std::vector<float> st(std::size_t(640) * 360 * 2, 0.25f);
  const DataLayer layer{"st", {"s", "t"}, st};
  for (const std::string name : {"h.exr", "f.exr", "l.exr", "p.png"}) {
    std::string first;
    for (int threads : {1, 2, 4}) {
      FrameWriteSettings settings{
          .depth = name == "f.exr" ? OutputDepth::float32 : OutputDepth::half, .fps = {24, 1}};
      if (name == "p.png") settings.depth = OutputDepth::uint8;
      settings.encoder_threads = threads;
      const std::string path = dir.file(std::to_string(threads) + name);
      if (name == "l.exr") {
        ASSERT_TRUE(write_frame(path, image, settings, nullptr, {&layer, 1}));
      } else {
        ASSERT_TRUE(write_frame(path, image, settings));
      }
      const std::string bytes = read_bytes(path);
      ASSERT_GT(bytes.size(), 1000u);
      if (first.empty()) first = bytes;
      EXPECT_EQ(bytes, first) << name << " with " << threads << " encoder threads";
    }
  }
}

TEST(Sequence, SingleFrameAndChunkTailGetIdleThreadsAndTheSameBytes) {
  TempDir dir;
  Scene scene = moving_scene();
  scene.output.depth = OutputDepth::half;
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  auto render = [&](int threads, std::vector<int> frames, const std::string& name) {
    ThreadLimit limit(threads);
    std::vector<int> encoder_threads;
    SequenceJob options;
    options.frames = std::move(frames);
    options.output_pattern = dir.file(name + ".#.exr");
    options.on_frame_done = [&](const FrameDone& f) {
      encoder_threads.push_back(f.encoder_threads);
    };
    render_sequence(prepared, options);
    return encoder_threads;
  };
  // A single frame: the encoder gets both threads.
  EXPECT_EQ(render(1, {2}, "one"), std::vector<int>{1});
  EXPECT_EQ(render(2, {2}, "two"), std::vector<int>{2});
  EXPECT_EQ(read_bytes(dir.file("one.2.exr")), read_bytes(dir.file("two.2.exr")));
  // A chunk's tail: frames finishing while fewer remain than threads share the idle ones.
  EXPECT_EQ(render(1, {1, 2, 3}, "serial"), (std::vector<int>{1, 1, 1}));
  for (int threads : render(2, {1, 2, 3}, "tail")) {
    EXPECT_GE(threads, 1);
    EXPECT_LE(threads, 2);
  }
  for (const char* f : {"1", "2", "3"}) {
    EXPECT_EQ(read_bytes(dir.file(std::string("serial.") + f + ".exr")),
              read_bytes(dir.file(std::string("tail.") + f + ".exr")))
        << "frame " << f;
  }
}

TEST(Sequence, ReportSplitsFrameTimeIntoRenderAndEncode) {
  TempDir dir;
  const Scene scene = moving_scene();
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(32, 32));
  ThreadLimit limit(1);  // serial: the frames' summed time fits in the elapsed time
  SequenceJob options;
  options.frames = {2};
  options.output_pattern = dir.file("f.####.png");
  render_sequence(prepared, options);
  std::vector<FrameDone> done;
  options.frames = {1, 2, 3, 4};
  options.existing = ExistingFiles::skip;
  options.on_frame_done = [&](const FrameDone& f) { done.push_back(f); };
  const SequenceReport report = render_sequence(prepared, options);
  ASSERT_EQ(done.size(), 4u);
  double render = 0.0, encode = 0.0;
  for (const FrameDone& f : done) {
    EXPECT_EQ(f.total, 4);
    if (f.frame == 2) {
      EXPECT_TRUE(f.skipped);
      EXPECT_EQ(f.render_seconds, 0.0);
      EXPECT_EQ(f.encode_seconds, 0.0);
      continue;
    }
    EXPECT_FALSE(f.skipped);
    EXPECT_GT(f.render_seconds, 0.0);
    EXPECT_GT(f.encode_seconds, 0.0);
    EXPECT_EQ(f.seconds, f.render_seconds + f.encode_seconds);
    render += f.render_seconds;
    encode += f.encode_seconds;
  }
  EXPECT_EQ(report.rendered, 3);
  EXPECT_NEAR(report.render_seconds, render, 1e-12);
  EXPECT_NEAR(report.encode_seconds, encode, 1e-12);
  EXPECT_LE(report.render_seconds + report.encode_seconds, report.seconds);
}

TEST(Sequence, PngIsSrgbAndExrIsLinearPremultiplied) {
  TempDir dir;
  Image image(2, 1);
  const float linear_half[4] = {0.5f * 0.214041f, 0.5f * 0.214041f, 0.5f * 0.214041f, 0.5f};
  std::copy(linear_half, linear_half + 4, image.at(0, 0));
  const float opaque[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  std::copy(opaque, opaque + 4, image.at(1, 0));
  write_frame(dir.file("p.png"), image, {});
  write_frame(dir.file("p.exr"), image, {.depth = OutputDepth::float32, .fps = {24, 1}});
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
