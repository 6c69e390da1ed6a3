// `cage:`: a list of points, or `{trace: {…}}` whose options are read here (the traced cage
// itself is filled in by renderer/trace, which reads the image).

#include <gtest/gtest.h>

#include "tests/scene/scene_text.h"
#include "tests/scene/section_reader.h"

namespace morphox {
namespace {

using testing::read_section;
using testing::SectionRead;

SectionRead read_cage_text(const std::string& yaml) {
  return read_section(yaml, yaml_io::read_cage);
}

TEST(ReadCage, AListOfPointsIsTheRestCageAtItsPosition) {
  const SectionRead read = read_cage_text("cage: [[0, 0], [10, 0], [5, 8.5]]\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.cage, (std::vector<Vec2>{{0, 0}, {10, 0}, {5, 8.5}}));
  EXPECT_FALSE(read.scene.cage_trace);
  EXPECT_EQ(read.scene.cage_location.line, 1);
  EXPECT_EQ(read.scene.cage_location.column, 7);
}

// An empty cage and the `cage` path marked unparsed: validation then says nothing more about it.
TEST(ReadCage, AMalformedListLeavesNoCageAndMarksItUnparsed) {
  const SectionRead read = read_cage_text("cage: [[0, 0], [10], [5, 8]]\n");
  EXPECT_TRUE(read.scene.cage.empty());
  EXPECT_TRUE(read.unparsed.contains("cage"));
  EXPECT_EQ(read.messages(),
            "s.yaml:1:16: error: cage[1]: expected a point [x, y], got a list of 1 values\n");
}

TEST(ReadCage, ANumberIsNeitherPointsNorATrace) {
  testing::expect_one_error("morphox: 1\nimage: a.png\ncage: 5\n", 3, 7,
                            "cage: expected a list of points");
}

TEST(ReadCage, TraceAloneTakesEveryOptionsDefault) {
  const SectionRead read = read_cage_text("cage:\n  trace:\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  ASSERT_TRUE(read.scene.cage_trace);
  const CageTrace& trace = *read.scene.cage_trace;
  EXPECT_FALSE(trace.alpha);
  EXPECT_EQ(trace.margin, 4.0);
  EXPECT_EQ(trace.tolerance, 1.0);
  EXPECT_FALSE(trace.vertices);
  EXPECT_FALSE(trace.largest);
  EXPECT_TRUE(read.scene.cage.empty());
  EXPECT_EQ(read.scene.locations.at("cage.trace").line, 2);
}

TEST(ReadCage, EveryTraceOptionIsRead) {
  const SectionRead read = read_cage_text(
      "cage: {trace: {alpha: 0.25, margin: 2, tolerance: 0.5, vertices: 12, largest: true}}\n");
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  ASSERT_TRUE(read.scene.cage_trace);
  const CageTrace& trace = *read.scene.cage_trace;
  EXPECT_EQ(trace.alpha, 0.25);
  EXPECT_EQ(trace.margin, 2.0);
  EXPECT_EQ(trace.tolerance, 0.5);
  EXPECT_EQ(trace.vertices, 12);
  EXPECT_TRUE(trace.largest);
  EXPECT_EQ(read.scene.locations.at("cage.trace.vertices").column, 66);
}

TEST(ReadCage, LargestIsTrueOrFalse) {
  const SectionRead read = read_cage_text("cage: {trace: {largest: yes}}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:25: error: cage.trace.largest: expected true or false, got 'yes'\n");
  EXPECT_TRUE(read.unparsed.contains("cage.trace.largest"));
  EXPECT_FALSE(read.scene.cage_trace->largest);
}

TEST(ReadCage, TraceOptionsHaveTheirTypes) {
  const SectionRead read =
      read_cage_text("cage: {trace: {alpha: half, margin: [1], vertices: 7.5}}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:23: error: cage.trace.alpha: expected a number, got 'half'\n"
            "s.yaml:1:37: error: cage.trace.margin: expected a number, got a list\n"
            "s.yaml:1:52: error: cage.trace.vertices: expected a whole number, got '7.5'\n");
  EXPECT_FALSE(read.scene.cage_trace->alpha);
  EXPECT_FALSE(read.scene.cage_trace->vertices);
}

TEST(ReadCage, AnUnknownTraceOptionListsTheKnownOnes) {
  const SectionRead read = read_cage_text("cage: {trace: {margn: 2}}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:16: error: unknown key 'margn' in cage.trace (expected one of: alpha, "
            "margin, tolerance, vertices, largest)\n");
}

TEST(ReadCage, AMapWithoutTraceIsRefusedAndMarkedUnparsed) {
  const SectionRead read = read_cage_text("cage: {outline: 2}\n");
  EXPECT_EQ(read.messages(),
            "s.yaml:1:8: error: unknown key 'outline' in cage (expected one of: trace)\n"
            "s.yaml:1:7: error: missing required key 'trace' in cage\n");
  EXPECT_FALSE(read.scene.cage_trace);
  EXPECT_TRUE(read.unparsed.contains("cage"));
}

}  // namespace
}  // namespace morphox
