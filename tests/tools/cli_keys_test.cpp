// End-to-end tests of keyframe animation through the command line: `morphox poses` in every
// interpolation mode, and `render --frames` of one frame equal to the same frame of a whole
// render (no state carried between frames, motion blur included).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::lines_of;
using testing::slurp;
using testing::TempDir;

// Runs the morphox binary; returns the exit code and fills `out` with its standard output.
int run_morphox(const std::string& args, const TempDir& dir, std::string& out) {
  const testing::CommandResult r = testing::run_cli(args, dir);
  out = r.out;
  return r.exit_code;
}

const std::string kStarImage =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/star.png";

std::string spin_scene(const std::string& mode, const std::string& extra = "") {
  return "morphox: 1\nimage: " + kStarImage +
         "\n"
         "cage: [[136, 136], [376, 136], [376, 376], [136, 376]]\n"
         "coordinates: {exterior: clear, mesh: {spacing: 32}}\n"
         "timeline:\n"
         "  frames: 1-9\n"
         "  interpolation: " +
         mode +
         "\n"
         "  keys:\n"
         "    - {frame: 1, pose: rest}\n"
         "    - {frame: 4, pose: {rotate: {degrees: 100}}, ease: ease-out,\n"
         "       continuity: 0.5}\n"
         "    - {frame: 9, pose: {from: previous, rotate: {degrees: 100}, scale: {by: 0.8}}}\n" +
         extra;
}

TEST(CliKeys, PosesPrintsEveryMode) {
  TempDir dir;
  std::vector<std::string> middles;
  for (const std::string mode : {"step", "linear", "catmull-rom", "tcb", "arap"}) {
    SCOPED_TRACE(mode);
    const std::string scene = dir.file(mode + ".yaml");
    std::ofstream(scene) << spin_scene(mode);
    std::string all, one;
    ASSERT_EQ(run_morphox("poses " + scene, dir, all), 0);
    const std::vector<std::string> lines = lines_of(all);
    ASSERT_EQ(lines.size(), 9u);
    EXPECT_EQ(lines[0], "1 136 136 376 136 376 376 136 376");  // the rest key, exactly
    ASSERT_EQ(run_morphox("poses " + scene + " --frames 3", dir, one), 0);
    EXPECT_EQ(one, lines[2] + "\n");
    middles.push_back(lines[5]);
  }
  // Every mode gives its own in-between.
  for (std::size_t i = 0; i < middles.size(); ++i) {
    for (std::size_t j = i + 1; j < middles.size(); ++j) EXPECT_NE(middles[i], middles[j]);
  }
}

TEST(CliKeys, OneFrameEqualsTheSameFrameOfAWholeRender) {
  TempDir dir;
  const std::string scene = dir.file("spin.yaml");
  std::ofstream(scene) << spin_scene("arap",
                                     "output:\n  path: unused.#.png\n"
                                     "  motion_blur: {shutter: 0.5, samples: 3}\n");
  std::string out;
  ASSERT_EQ(run_morphox("render " + scene + " -o " + dir.file("all.#.png") + " --progress none",
                        dir, out),
            0);
  ASSERT_EQ(run_morphox("render " + scene + " --frames 6 -o " + dir.file("one.#.png") +
                            " --progress none -t 1",
                        dir, out),
            0);
  const std::string whole = slurp(dir.file("all.6.png")), alone = slurp(dir.file("one.6.png"));
  ASSERT_FALSE(whole.empty());
  EXPECT_EQ(whole, alone);
}

}  // namespace
}  // namespace morphox
