// `output:`: the frame path (its extension decides the depths, compression and passes that
// fit), depth, passes and motion blur. Compression spellings have their own tests
// (compression_test.cpp), and the per-format depth table scene_defaults_test.cpp.

#include <gtest/gtest.h>

#include "tests/scene/scene_text.h"
#include "tests/scene/section_reader.h"

namespace morphox {
namespace {

using testing::all_errors;
using testing::expect_one_error;
using testing::load_test_scene;
using testing::read_section;
using testing::SectionRead;
const std::string& head = testing::square_scene_head;

SectionRead read_output_text(const std::string& yaml) {
  return read_section(yaml, yaml_io::read_output);
}

TEST(ReadOutput, ThePathResolvesAgainstTheScenesFolder) {
  const SectionRead read = read_output_text("output:\n  path: out/f.####.png\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.output.path, "/shots/out/f.####.png");
  EXPECT_EQ(read.scene.output_location.line, 2);
  EXPECT_EQ(read.scene.output_location.column, 3);
}

TEST(ReadOutput, ThePathIsNonEmptyText) {
  EXPECT_EQ(read_output_text("output: {path: ''}\n").messages(),
            "s.yaml:1:16: error: output.path: must not be empty\n");
  EXPECT_EQ(read_output_text("output: {path: [a.png]}\n").messages(),
            "s.yaml:1:16: error: output.path: expected text, got a list\n");
}

TEST(ReadOutput, OutputDepthDefaultsPerFormat) {
  SceneLoadResult r = load_test_scene(head + "output: {path: a.####.exr}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.output.depth, OutputDepth::half);
  r = load_test_scene(head + "output: {path: a.####.PNG, depth: 16}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.output.depth, OutputDepth::uint16);
  r = load_test_scene(head + "output: {path: a.####.tif, depth: float}\n");
  ASSERT_TRUE(r.ok()) << all_errors(r);
}

TEST(ReadOutput, OutputChecks) {
  expect_one_error(head + "output: {path: out.gif}\n", 4, 16, "unsupported image format '.gif'");
  expect_one_error(head + "output: {path: a.png, depth: half}\n", 4, 30,
                   "half is not valid for .png (expected 8 or 16)");
  expect_one_error(head + "output: {path: a.exr, depth: 8}\n", 4, 30, "expected half or float");
  expect_one_error(head + "output: {path: a.exr, depth: 12}\n", 4, 30,
                   "expected 8, 16, half or float");
  expect_one_error(head + "output: {path: a.png, passes: [rgba, st]}\n", 4, 38,
                   "needs an .exr output");
  expect_one_error(head + "output: {path: a.exr, passes: [rgba, rgba]}\n", 4, 38, "listed twice");
}

// The path is read first, whatever the order of the keys in the file.
TEST(ReadOutput, DepthAndPassesWrittenBeforeThePathAreCheckedAgainstIt) {
  const SectionRead read = read_output_text("output: {depth: half, passes: [st], path: a.png}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:17: error: output.depth: half is not valid for .png (expected 8 or 16)\n"
            "s.yaml:1:32: error: output.passes: pass 'st' needs an .exr output (output.path is "
            ".png)\n");
}

// `render -o` may give the path later; the renderer then picks what fits (scene_defaults.h).
TEST(ReadOutput, WithoutAPathAnyDepthAndPassIsAccepted) {
  const SectionRead read = read_output_text("output: {depth: half, passes: [rgba, motion]}\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.output.depth, OutputDepth::half);
  EXPECT_EQ(read.scene.output.passes, (std::vector<Pass>{Pass::rgba, Pass::motion}));
}

TEST(ReadOutput, AnUnsupportedFormatIsReportedOnce) {
  const SectionRead read = read_output_text("output: {path: a.bmp, depth: half, passes: [st]}\n");
  ASSERT_EQ(read.errors.size(), 1u) << read.messages();
  EXPECT_EQ(read.messages().rfind("s.yaml:1:16: error: output.path: unsupported image format", 0),
            0u)
      << read.messages();
  EXPECT_TRUE(read.scene.output.path.empty());
}

TEST(ReadOutput, PassesReplaceTheDefaultRgba) {
  EXPECT_EQ(read_output_text("output: {}\n").scene.output.passes, (std::vector<Pass>{Pass::rgba}));
  EXPECT_EQ(read_output_text("output: {path: a.exr, passes: [coverage, st]}\n").scene.output.passes,
            (std::vector<Pass>{Pass::coverage, Pass::st}));
}

TEST(ReadOutput, EachPassIsANameListedOnce) {
  const SectionRead read = read_output_text("output: {passes: [st, depth, st, motion]}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:23: error: output.passes[1]: expected rgba, st, coverage, motion, layers or "
            "cryptomatte, got "
            "'depth'\n"
            "s.yaml:1:30: error: output.passes: pass 'st' is listed twice\n");
  EXPECT_EQ(read.scene.output.passes, (std::vector<Pass>{Pass::st, Pass::motion}));
  EXPECT_EQ(read_output_text("output: {passes: rgba}\n").messages(),
            "s.yaml:1:18: error: output.passes: expected a list, got 'rgba'\n");
}

TEST(ReadOutput, MotionBlurShutterAndSamplesIncludeTheirBounds) {
  const SectionRead low = read_output_text("output: {motion_blur: {shutter: 0, samples: 1}}\n");
  ASSERT_TRUE(low.errors.empty()) << low.messages();
  EXPECT_EQ(low.scene.output.motion_blur.shutter, 0.0);
  const SectionRead high = read_output_text("output: {motion_blur: {shutter: 1, samples: 256}}\n");
  ASSERT_TRUE(high.errors.empty()) << high.messages();
  EXPECT_EQ(high.scene.output.motion_blur.shutter, 1.0);
  EXPECT_EQ(high.scene.output.motion_blur.samples, 256);
  const SectionRead over = read_output_text("output: {motion_blur: {samples: 257}}\n");
  EXPECT_EQ(over.messages(),
            "s.yaml:1:33: error: output.motion_blur.samples: must be from 1 to 256, got 257\n");
  EXPECT_EQ(over.scene.output.motion_blur.samples, 1);
}

}  // namespace
}  // namespace morphox
