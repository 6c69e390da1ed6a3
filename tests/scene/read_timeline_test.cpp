// `timeline:`: the frame rate's spellings, the frame list, the default interpolation and each
// key's fields (frame, pose, interpolation, ease, tension / continuity / bias).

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

SectionRead read_timeline_text(const std::string& yaml) {
  return read_section(yaml, yaml_io::read_timeline);
}

// The one diagnostic of `timeline: {fps: VALUE}`, formatted.
std::string fps_error(const std::string& value) {
  return read_timeline_text("timeline: {fps: " + value + "}\n").messages();
}

// ---- fps ----

TEST(ReadTimeline, FpsForms) {
  auto fps = [](const std::string& value) {
    SceneLoadResult r = load_test_scene(head + "timeline: {fps: " + value + "}\n");
    EXPECT_TRUE(r.ok()) << value << "\n" << all_errors(r);
    return std::pair(r.scene.timeline.fps.numerator, r.scene.timeline.fps.denominator);
  };
  EXPECT_EQ(fps("30"), std::pair(30, 1));
  EXPECT_EQ(fps("12.5"), std::pair(25, 2));
  EXPECT_EQ(fps("29.97"), std::pair(30000, 1001));
  EXPECT_EQ(fps("23.976"), std::pair(24000, 1001));
  EXPECT_EQ(fps("\"48/2\""), std::pair(24, 1));
  expect_one_error(head + "timeline: {fps: 0}\n", 4, 17, "greater than 0");
  expect_one_error(head + "timeline: {fps: -24}\n", 4, 17, "greater than 0");
  expect_one_error(head + "timeline: {fps: 24/0}\n", 4, 17, "greater than 0");
  expect_one_error(head + "timeline: {fps: fast}\n", 4, 17, "frame rate");
}

TEST(ReadTimeline, FpsWithoutTheSectionIs24) {
  EXPECT_EQ(read_timeline_text("timeline: {}\n").scene.timeline.fps.numerator, 24);
  EXPECT_EQ(read_timeline_text("timeline: {}\n").scene.timeline.fps.denominator, 1);
}

TEST(ReadTimeline, FpsDecimalsTakeAtMostSixPlaces) {
  const SectionRead six = read_timeline_text("timeline: {fps: 12.000125}\n");
  ASSERT_TRUE(six.errors.empty()) << six.messages();
  EXPECT_EQ(six.scene.timeline.fps.numerator, 96001);
  EXPECT_EQ(six.scene.timeline.fps.denominator, 8000);
  EXPECT_EQ(fps_error("12.0001255"),
            "s.yaml:1:17: error: timeline.fps: frame rate '12.0001255' has too many decimals; "
            "write it as a ratio N/D\n");
  // An exponent hides the number of decimals.
  EXPECT_EQ(fps_error("1.25e1"),
            "s.yaml:1:17: error: timeline.fps: frame rate '1.25e1' has too many decimals; write "
            "it as a ratio N/D\n");
}

TEST(ReadTimeline, FpsIsAtMostAMillion) {
  EXPECT_TRUE(read_timeline_text("timeline: {fps: 1000000}\n").errors.empty());
  EXPECT_EQ(fps_error("1000001"),
            "s.yaml:1:17: error: timeline.fps: frame rate is too large: '1000001'\n");
}

TEST(ReadTimeline, FpsIsANumberOrARatioOfWholeNumbers) {
  EXPECT_EQ(fps_error("[24]"),
            "s.yaml:1:17: error: timeline.fps: expected a frame rate (24, 29.97 or 24000/1001), "
            "got a list\n");
  EXPECT_EQ(fps_error("24/1.5"),
            "s.yaml:1:17: error: timeline.fps: expected a frame rate (24, 29.97 or 24000/1001), "
            "got '24/1.5'\n");
  EXPECT_TRUE(read_timeline_text("timeline: {fps: [24]}\n").unparsed.contains("timeline.fps"));
}

// ---- frames and interpolation ----

TEST(ReadTimeline, FramesKeepTheirTextAndTheirList) {
  const SectionRead read = read_timeline_text("timeline: {frames: \"1-3,10\"}\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.timeline.frames_spec, "1-3,10");
  EXPECT_EQ(read.scene.timeline.frames, (std::vector<int>{1, 2, 3, 10}));
}

TEST(ReadTimeline, FramesSpec) {
  expect_one_error(head + "timeline: {frames: 1-10foo}\n", 4, 20, "'1-10foo'");
  expect_one_error(head + "timeline: {frames: \"1,,2\"}\n", 4, 20, "empty item");
}

TEST(ReadTimeline, TheDefaultInterpolationIsLinearOrTheOneNamed) {
  EXPECT_EQ(read_timeline_text("timeline: {}\n").scene.timeline.interpolation,
            Interpolation::linear);
  EXPECT_EQ(
      read_timeline_text("timeline: {interpolation: catmull-rom}\n").scene.timeline.interpolation,
      Interpolation::catmull_rom);
}

// ---- keys ----

TEST(ReadTimeline, AKeysFieldsAreRead) {
  const SectionRead read = read_timeline_text(
      "timeline:\n"
      "  keys:\n"
      "    - {frame: 4, pose: rest, interpolation: tcb, ease: ease-out,\n"
      "       tension: 0.5, continuity: -1, bias: 1}\n"
      "    - {frame: 9, pose: previous}\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  const std::vector<Key>& keys = read.scene.timeline.keys;
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0].frame, 4);
  EXPECT_EQ(keys[0].pose.base, PoseSpec::Base::rest);
  EXPECT_EQ(keys[0].interpolation, Interpolation::tcb);
  EXPECT_EQ(keys[0].ease.bezier, (std::array<double, 4>{0.0, 0.0, 0.58, 1.0}));
  EXPECT_EQ(keys[0].tcb.tension, 0.5);
  EXPECT_EQ(keys[0].tcb.continuity, -1.0);
  EXPECT_EQ(keys[0].tcb.bias, 1.0);
  EXPECT_EQ(keys[0].location.line, 3);
  EXPECT_EQ(keys[0].location.column, 7);
  // Unset: the timeline's interpolation, a linear ease, zero TCB parameters.
  EXPECT_FALSE(keys[1].interpolation);
  EXPECT_TRUE(keys[1].ease.is_linear());
  EXPECT_EQ(keys[1].tcb.tension, 0.0);
}

TEST(ReadTimeline, AKeyThatIsNotAMapIsMarkedUnparsed) {
  const SectionRead read = read_timeline_text("timeline: {keys: [5]}\n");
  EXPECT_EQ(read.messages(), "s.yaml:1:19: error: timeline.keys[0]: expected a map, got '5'\n");
  EXPECT_TRUE(read.unparsed.contains("timeline.keys[0]"));
  EXPECT_EQ(read.scene.timeline.keys.size(), 1u);  // kept, so later keys keep their index
}

TEST(ReadTimeline, TensionContinuityAndBiasLieInMinusOneToOne) {
  const SectionRead read = read_timeline_text(
      "timeline: {keys: [{frame: 1, pose: rest, tension: 1.5, continuity: -2, bias: x}]}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:51: error: timeline.keys[0].tension: must lie in [-1, 1], got 1.5\n"
            "s.yaml:1:68: error: timeline.keys[0].continuity: must lie in [-1, 1], got -2\n"
            "s.yaml:1:78: error: timeline.keys[0].bias: expected a number, got 'x'\n");
  EXPECT_TRUE(read.unparsed.contains("timeline.keys[0].tension"));
  EXPECT_TRUE(read.unparsed.contains("timeline.keys[0].continuity"));
}

TEST(ReadTimeline, EasingParsedFully) {
  SceneLoadResult r =
      load_test_scene(head +
                      "timeline:\n  keys:\n    - {frame: 1, pose: rest, ease: ease-in-out}\n"
                      "    - {frame: 2, pose: rest, ease: [0.1, -0.5, 0.9, 1.5]}\n");
  EXPECT_TRUE(r.ok()) << all_errors(r);
  EXPECT_EQ(r.scene.timeline.keys[0].ease.bezier, (std::array<double, 4>{0.42, 0, 0.58, 1}));
  EXPECT_EQ(r.scene.timeline.keys[1].ease.bezier, (std::array<double, 4>{0.1, -0.5, 0.9, 1.5}));
}

TEST(ReadTimeline, EaseKeywordsAndTheBezierRange) {
  expect_one_error(
      head + "timeline:\n  keys:\n    - {frame: 1, pose: rest, ease: [1.5, 0, 0.5, 1]}\n", 6, 37,
      "x1 must lie in [0, 1]");
  expect_one_error(head + "timeline:\n  keys:\n    - {frame: 1, pose: rest, ease: wobble}\n", 6, 36,
                   "expected linear, ease, ease-in");
}

TEST(ReadTimeline, ABezierEaseHasFourNumbersAndX2InZeroToOne) {
  const std::string key = "timeline: {keys: [{frame: 1, pose: rest, ease: ";
  EXPECT_EQ(read_timeline_text(key + "[0, 0, 1]}]}\n").messages(),
            "s.yaml:1:48: error: timeline.keys[0].ease: expected linear, ease, ease-in, ease-out, "
            "ease-in-out or [x1, y1, x2, y2], got a list\n");
  EXPECT_EQ(read_timeline_text(key + "[0, 0, -0.1, 1]}]}\n").messages(),
            "s.yaml:1:55: error: timeline.keys[0].ease: x2 must lie in [0, 1], got -0.1\n");
  EXPECT_EQ(read_timeline_text(key + "[0, y, 1, 1]}]}\n").messages(),
            "s.yaml:1:52: error: timeline.keys[0].ease[1]: expected a number, got 'y'\n");
  // A refused ease leaves the key's ease linear.
  EXPECT_TRUE(
      read_timeline_text(key + "[0, 0, 2, 1]}]}\n").scene.timeline.keys[0].ease.is_linear());
}

}  // namespace
}  // namespace morphox
