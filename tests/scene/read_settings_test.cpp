// The sections that are plain settings: canvas, groups, coordinates and sampling. Each is
// read alone (section_reader.h), so a default here is the reader's, not another section's.

#include <gtest/gtest.h>

#include "tests/scene/scene_text.h"
#include "tests/scene/section_reader.h"

namespace morphox {
namespace {

using testing::expect_one_error;
using testing::read_section;
using testing::SectionRead;
const std::string& head = testing::square_scene_head;

// ---- canvas ----

TEST(ReadCanvas, EveryFieldIsRead) {
  const SectionRead read =
      read_section("canvas: {size: [640, 360], offset: [3, -4.5], background: [0, 0.5, 1, 1]}\n",
                   yaml_io::read_canvas);
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  const CanvasSettings& canvas = read.scene.canvas;
  EXPECT_EQ(canvas.size, (std::array<int, 2>{640, 360}));
  EXPECT_EQ(canvas.offset, (Vec2{3, -4.5}));
  EXPECT_EQ(canvas.background, (std::array<float, 4>{0, 0.5f, 1, 1}));
}

TEST(ReadCanvas, AnEmptySectionKeepsTheDefaults) {
  const SectionRead read = read_section("canvas: {}\n", yaml_io::read_canvas);
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_FALSE(read.scene.canvas.size);  // the source image's size
  EXPECT_EQ(read.scene.canvas.offset, (Vec2{0, 0}));
  EXPECT_EQ(read.scene.canvas.background, (std::array<float, 4>{0, 0, 0, 0}));
}

TEST(ReadCanvas, ABadSizeLeavesTheSizeUnset) {
  const SectionRead zero = read_section("canvas: {size: [0, 10]}\n", yaml_io::read_canvas);
  EXPECT_EQ(zero.messages(),
            "s.yaml:1:17: error: canvas.size: width and height must be greater than 0, got 0\n");
  EXPECT_FALSE(zero.scene.canvas.size);
  const SectionRead one = read_section("canvas: {size: 512}\n", yaml_io::read_canvas);
  EXPECT_EQ(one.messages(),
            "s.yaml:1:16: error: canvas.size: expected [width, height] or fit, got '512'\n");
  EXPECT_FALSE(one.scene.canvas.size);
  EXPECT_TRUE(one.unparsed.contains("canvas.size"));
}

TEST(ReadCanvas, ABadBackgroundChannelIsReportedAtItself) {
  const SectionRead read =
      read_section("canvas: {background: [0.5, x, 1, 1]}\n", yaml_io::read_canvas);
  EXPECT_EQ(read.messages(),
            "s.yaml:1:28: error: canvas.background[1]: expected a number, got 'x'\n");
  const SectionRead scalar = read_section("canvas: {background: 1}\n", yaml_io::read_canvas);
  EXPECT_EQ(scalar.messages(),
            "s.yaml:1:22: error: canvas.background: expected 4 numbers [r, g, b, a], got '1'\n");
}

TEST(ReadCanvas, CanvasChecks) {
  expect_one_error(head + "canvas: {size: [0, 10]}\n", 4, 17, "must be greater than 0");
  expect_one_error(head + "canvas: {size: [10, 1.5]}\n", 4, 21, "expected a whole number");
  expect_one_error(head + "canvas: {background: [0, 0, 0]}\n", 4, 22,
                   "expected 4 numbers [r, g, b, a], got 3 values");
}

// ---- groups ----

TEST(ReadGroups, AnyNameNamesItsListOfVertices) {
  const SectionRead read =
      read_section("groups: {arm: [0, 2], leg: [], Tail_2: [3]}\n", yaml_io::read_groups);
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.groups, (std::map<std::string, std::vector<int>>{
                                   {"arm", {0, 2}}, {"leg", {}}, {"Tail_2", {3}}}));
}

TEST(ReadGroups, AGroupIsAListOfWholeNumbers) {
  const SectionRead read = read_section("groups: {arm: 3, leg: [1, x]}\n", yaml_io::read_groups);
  EXPECT_EQ(read.messages(),
            "s.yaml:1:15: error: groups.arm: expected a list, got '3'\n"
            "s.yaml:1:27: error: groups.leg[1]: expected a whole number, got 'x'\n");
  EXPECT_FALSE(read.scene.groups.contains("arm"));
  EXPECT_EQ(read.scene.groups.at("leg"), (std::vector<int>{1}));
  EXPECT_TRUE(read.unparsed.contains("groups.leg"));
}

// ---- coordinates ----

TEST(ReadCoordinates, EveryFieldIsRead) {
  const SectionRead read = read_section(
      "coordinates: {method: green, mapping: forward, exterior: clear,\n"
      "  mesh: {spacing: 4, tolerance: 0.002, map_tolerance: 0.05},\n"
      "  green: {open_edges: [2, 0]}}\n",
      yaml_io::read_coordinates);
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  const CoordinateSettings& c = read.scene.coordinates;
  EXPECT_EQ(c.method, CoordinateMethod::green);
  EXPECT_EQ(c.mapping, Mapping::forward);
  EXPECT_EQ(c.exterior, Exterior::clear);
  EXPECT_EQ(c.mesh.spacing, 4.0);
  EXPECT_EQ(c.mesh.tolerance, 0.002);
  EXPECT_EQ(c.mesh.map_tolerance, 0.05);
  EXPECT_EQ(c.green.open_edges, (std::vector<int>{2, 0}));
}

TEST(ReadCoordinates, ExteriorDefaultsDependOnMethod) {
  for (const char* method : {"harmonic", "green"}) {
    SceneLoadResult r = testing::load_test_scene(head + "coordinates: {method: " + method + "}\n");
    EXPECT_EQ(r.scene.coordinates.exterior, Exterior::clear) << method;
  }
  SceneLoadResult r =
      testing::load_test_scene(head + "coordinates: {method: harmonic, exterior: deform}\n");
  EXPECT_EQ(r.scene.coordinates.exterior, Exterior::deform);
}

TEST(ReadCoordinates, MeshSizesMustBeGreaterThanZero) {
  expect_one_error(head + "coordinates: {mesh: {spacing: 0}}\n", 4, 31, "must be greater than 0");
  expect_one_error(head + "coordinates: {mesh: {spacing: -2}}\n", 4, 31, "must be greater than 0");
  const SectionRead read = read_section("coordinates: {mesh: {tolerance: 0, map_tolerance: -1}}\n",
                                        yaml_io::read_coordinates);
  EXPECT_EQ(read.messages(),
            "s.yaml:1:33: error: coordinates.mesh.tolerance: must be greater than 0, got 0\n"
            "s.yaml:1:51: error: coordinates.mesh.map_tolerance: must be greater than 0, got -1\n");
}

TEST(ReadCoordinates, OpenEdgesAreAListOfWholeNumbers) {
  const SectionRead scalar =
      read_section("coordinates: {green: {open_edges: 2}}\n", yaml_io::read_coordinates);
  EXPECT_EQ(scalar.messages(),
            "s.yaml:1:35: error: coordinates.green.open_edges: expected a list, got '2'\n");
  const SectionRead item =
      read_section("coordinates: {green: {open_edges: [1, a]}}\n", yaml_io::read_coordinates);
  EXPECT_EQ(item.messages(),
            "s.yaml:1:39: error: coordinates.green.open_edges[1]: expected a whole number, got "
            "'a'\n");
  EXPECT_EQ(item.scene.coordinates.green.open_edges, (std::vector<int>{1}));
  EXPECT_TRUE(item.unparsed.contains("coordinates.green.open_edges"));
}

// ---- sampling ----

TEST(ReadSampling, FilterAndFeatherAreRead) {
  const SectionRead read =
      read_section("sampling: {filter: ewa, feather: 2.5}\n", yaml_io::read_sampling);
  ASSERT_TRUE(read.errors.empty()) << read.messages();
  EXPECT_EQ(read.scene.sampling.filter, Filter::ewa);
  EXPECT_EQ(read.scene.sampling.feather, 2.5);
}

TEST(ReadSampling, FeatherRunsFromZeroTo10000Pixels) {
  for (const char* ok : {"0", "10000"}) {
    const SectionRead read =
        read_section(std::string("sampling: {feather: ") + ok + "}\n", yaml_io::read_sampling);
    EXPECT_TRUE(read.errors.empty()) << read.messages();
  }
  const SectionRead read = read_section("sampling: {feather: 10000.5}\n", yaml_io::read_sampling);
  EXPECT_EQ(read.messages(),
            "s.yaml:1:21: error: sampling.feather: must be from 0 to 10000 pixels, got 10000.5\n");
  EXPECT_EQ(read.scene.sampling.feather, 0.0);
  EXPECT_TRUE(read.unparsed.contains("sampling.feather"));
}

}  // namespace
}  // namespace morphox
