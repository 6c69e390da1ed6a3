// Positions, offsets, radii and scale factors are refused beyond ±kMaxCoordinate where the
// scene gives them, and key poses that operations carry beyond it are refused at the key: at
// load (and so at `check`) time, each with its file, line and column.

#include <gtest/gtest.h>

#include <string>

#include "scene/scene_io.h"
#include "scene/scene_validate.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;

SceneLoadResult load(const std::string& text) {
  return load_scene_string(text, "s.yaml", ".");
}

TEST(CoordinateRange, CageVertexBeyondTheRangeIsAnErrorAtTheNumber) {
  const SceneLoadResult r = load(
      "morphox: 1\n"
      "image: star.png\n"
      "cage: [[0, 0], [1e308, 0], [100, 100]]\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(format_diagnostic(r.errors[0]),
            "s.yaml:3:17: error: cage[1][0]: 1e+308 is out of range (positions, offsets, radii "
            "and scale factors must be within ±1e+06)")
      << all_errors(r);
}

TEST(CoordinateRange, TheBoundItselfIsAcceptedAndJustBeyondIsNot) {
  EXPECT_TRUE(
      load("morphox: 1\nimage: a.png\ncage: [[-1000000, 0], [1000000, 0], [0, 1000000]]\n").ok());
  const SceneLoadResult r =
      load("morphox: 1\nimage: a.png\ncage: [[-1000000.5, 0], [1000000, 0], [0, 1000000]]\n");
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(r.errors[0].location.line, 3);
  EXPECT_EQ(r.errors[0].location.column, 9);
}

TEST(CoordinateRange, EveryKindOfNumberIsChecked) {
  const std::string head = testing::square_scene_head + "timeline:\n  keys:\n";
  struct Case {
    std::string field;  // the key's text
    std::string path;   // expected at the start of the message
  };
  const Case cases[] = {
      {"[[0, 0], [100, 0], [100, 2e6], [0, 100]]", "timeline.keys[1].pose[2][1]"},
      {"{translate: [5e6, 0]}", "timeline.keys[1].pose.translate[0]"},
      {"{translate: {by: [0, -3e6]}}", "timeline.keys[1].pose.translate.by[1]"},
      {"{rotate: {degrees: 10, pivot: [2e6, 0]}}", "timeline.keys[1].pose.rotate.pivot[0]"},
      {"{scale: {by: 2e6}}", "timeline.keys[1].pose.scale.by"},
      {"{scale: {by: [1, -2e6]}}", "timeline.keys[1].pose.scale.by[1]"},
      {"{move: {1: [0, 1e7]}}", "timeline.keys[1].pose.move.1.offset[1]"},
      {"{circle: {center: [0, 0], radius: 1e9}}", "timeline.keys[1].pose.circle.radius"},
      {"{regular: {center: [0, 9e6], radius: 5}}", "timeline.keys[1].pose.regular.center[1]"},
  };
  for (const Case& c : cases) {
    const SceneLoadResult r =
        load(head + "    - {frame: 1, pose: rest}\n    - {frame: 2, pose: " + c.field + "}\n");
    ASSERT_EQ(r.errors.size(), 1u) << c.field << "\n" << all_errors(r);
    EXPECT_EQ(r.errors[0].message.rfind(c.path + ": ", 0), 0u) << all_errors(r);
    EXPECT_NE(r.errors[0].message.find("out of range"), std::string::npos) << all_errors(r);
    EXPECT_EQ(r.errors[0].location.line, 7) << all_errors(r);
  }
  const SceneLoadResult offset =
      load(testing::square_scene_head + "canvas: {offset: [0, 1e300]}\n");
  ASSERT_EQ(offset.errors.size(), 1u) << all_errors(offset);
  EXPECT_EQ(offset.errors[0].message.rfind("canvas.offset[1]: ", 0), 0u) << all_errors(offset);
}

// Each number is in range, but the operations carry the pose beyond it.
TEST(CoordinateRange, APoseThatOperationsCarryBeyondTheRangeIsAnErrorAtItsKey) {
  const SceneLoadResult r = load(testing::square_scene_head +
                                 "timeline:\n"
                                 "  keys:\n"
                                 "    - {frame: 1, pose: rest}\n"
                                 "    - {frame: 9, pose: {scale: {by: 900000, pivot: [0, 0]}}}\n"
                                 "    - {frame: 12, pose: {from: key 9, translate: [-5, 0]}}\n");
  ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
  EXPECT_EQ(format_diagnostic(r.errors[0]),
            "s.yaml:7:24: error: timeline.keys[1].pose: moves cage vertex 1 to (9e+07, 0), out of "
            "range (a pose must stay within ±1000000 px)");
  EXPECT_EQ(r.errors[1].location.line, 8) << all_errors(r);
  // A large pose within the range is fine.
  EXPECT_TRUE(load(testing::square_scene_head +
                   "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n"
                   "    - {frame: 9, pose: {scale: {by: 9000, pivot: [0, 0]}}}\n")
                  .ok());
}

}  // namespace
}  // namespace morphox
