#include "scene/frame_spec.h"

#include <gtest/gtest.h>

namespace morphox {
namespace {

std::vector<int> frames(const std::string& spec) {
  FrameSpecResult r = parse_frame_spec(spec);
  EXPECT_TRUE(r.ok()) << spec << ": " << r.error;
  return r.frames;
}

TEST(FrameSpecParse, SingleFrame) {
  EXPECT_EQ(frames("7"), (std::vector<int>{7}));
}

TEST(FrameSpecParse, Range) {
  EXPECT_EQ(frames("1-4"), (std::vector<int>{1, 2, 3, 4}));
}

TEST(FrameSpecParse, RangeWithStep) {
  EXPECT_EQ(frames("1-10x3"), (std::vector<int>{1, 4, 7, 10}));
  EXPECT_EQ(frames("1-9x4"), (std::vector<int>{1, 5, 9}));
  EXPECT_EQ(frames("1-8x4"), (std::vector<int>{1, 5}));
}

TEST(FrameSpecParse, ReverseRangeCountsDown) {
  EXPECT_EQ(frames("5-1"), (std::vector<int>{5, 4, 3, 2, 1}));
  EXPECT_EQ(frames("10-1x3"), (std::vector<int>{10, 7, 4, 1}));
}

TEST(FrameSpecParse, NegativeFrames) {
  EXPECT_EQ(frames("-5"), (std::vector<int>{-5}));
  EXPECT_EQ(frames("-3-1"), (std::vector<int>{-3, -2, -1, 0, 1}));
  EXPECT_EQ(frames("-10--8"), (std::vector<int>{-10, -9, -8}));
  EXPECT_EQ(frames("-8--10"), (std::vector<int>{-8, -9, -10}));
}

TEST(FrameSpecParse, CommaListKeepsOrderAndDropsDuplicates) {
  EXPECT_EQ(frames("1-10,20,30-40x2"),
            (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 20, 30, 32, 34, 36, 38, 40}));
  EXPECT_EQ(frames("5,1-3,2,5,9"), (std::vector<int>{5, 1, 2, 3, 9}));
}

TEST(FrameSpecParse, WhitespaceAroundCommas) {
  EXPECT_EQ(frames(" 1 , 3-4 ,\t7 "), (std::vector<int>{1, 3, 4, 7}));
}

TEST(FrameSpecParse, InvalidFormsNameTheOffendingText) {
  struct Case {
    std::string spec;
    std::string named;
  };
  for (const Case& c : std::vector<Case>{{"1-10foo", "'1-10foo'"},
                                         {"1-", "'1-'"},
                                         {"x2", "'x2'"},
                                         {"1-10x0", "'1-10x0'"},
                                         {"1-10x-2", "'1-10x-2'"},
                                         {"1,,2", "'1,,2'"},
                                         {"1,", "'1,'"},
                                         {"1 - 3", "'1 - 3'"},
                                         {"1:10", "'1:10'"},
                                         {"3,abc", "'abc'"},
                                         {"99999999999", "'99999999999'"}}) {
    FrameSpecResult r = parse_frame_spec(c.spec);
    EXPECT_FALSE(r.ok()) << c.spec;
    EXPECT_NE(r.error.find(c.named), std::string::npos) << c.spec << " → " << r.error;
    EXPECT_TRUE(r.frames.empty());
  }
}

TEST(FrameSpecParse, EmptyIsAnError) {
  EXPECT_FALSE(parse_frame_spec("").ok());
  EXPECT_FALSE(parse_frame_spec("   ").ok());
}

TEST(FrameSpecParse, HugeRangeIsRefused) {
  FrameSpecResult r = parse_frame_spec("1-1000000000");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("1-1000000000"), std::string::npos);
}

TEST(FrameSpecPattern, HashRunsArePadded) {
  EXPECT_EQ(expand_frame_pattern("out/star.####.png", 7), "out/star.0007.png");
  EXPECT_EQ(expand_frame_pattern("f#.png", 12), "f12.png");
  EXPECT_EQ(expand_frame_pattern("a##_b###.exr", 5), "a05_b005.exr");
  EXPECT_EQ(expand_frame_pattern("x##.png", 12345), "x12345.png");
}

TEST(FrameSpecPattern, NegativeFramesPadTheMagnitude) {
  EXPECT_EQ(expand_frame_pattern("f####.png", -5), "f-0005.png");
  EXPECT_EQ(expand_frame_pattern("f%04d.png", -5), "f-0005.png");
}

TEST(FrameSpecPattern, PrintfPlaceholders) {
  EXPECT_EQ(expand_frame_pattern("f.%04d.png", 42), "f.0042.png");
  EXPECT_EQ(expand_frame_pattern("f.%d.png", 42), "f.42.png");
  EXPECT_EQ(expand_frame_pattern("100%%_%03d.png", 1), "100%_001.png");
  EXPECT_EQ(expand_frame_pattern("plain.png", 3), "plain.png");
}

TEST(FrameSpecPattern, HasPlaceholder) {
  EXPECT_TRUE(has_frame_placeholder("a.####.png"));
  EXPECT_TRUE(has_frame_placeholder("a.%04d.png"));
  EXPECT_TRUE(has_frame_placeholder("a.%d.png"));
  EXPECT_FALSE(has_frame_placeholder("a.png"));
  EXPECT_FALSE(has_frame_placeholder("100%%.png"));
  EXPECT_FALSE(has_frame_placeholder("a%s.png"));
}

}  // namespace
}  // namespace morphox
