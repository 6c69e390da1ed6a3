// Every failure a user can cause names its source: scene problems as `file:line:col: error:`
// at `check` time where they can be known there, flags by name, and failures while preparing
// or rendering with what was being done and to which file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::TempDir;

CommandResult run(const std::string& args, const TempDir& dir) {
  return testing::run_cli(args, dir);
}

// `morphox ARGS` exits 2 with exactly `err` on standard error.
void expect_usage_error(const std::string& args, const TempDir& dir, const std::string& err) {
  const CommandResult r = run(args, dir);
  EXPECT_EQ(r.exit_code, 2) << args;
  EXPECT_EQ(r.err, err) << args;
}

// A 96×64 source and a three-frame scene in `dir`; `cage` and `output` replace their lines.
std::string small_scene(const TempDir& dir, const std::string& cage = "[[8, 8], [88, 8], [48, 56]]",
                        const std::string& output = "out/f.####.png") {
  write_frame(dir.file("src.png"), testing::pattern_image(96, 64), {});
  std::ofstream(dir.file("scene.yaml")) << "morphox: 1\n"
                                           "image: src.png\n"
                                           "cage: "
                                        << cage
                                        << "\n"
                                           "timeline:\n"
                                           "  frames: 1-3\n"
                                           "  keys:\n"
                                           "    - {frame: 1, pose: rest}\n"
                                           "    - {frame: 3, pose: {rotate: {degrees: 20}}}\n"
                                           "output: {path: "
                                        << output << "}\n";
  return dir.file("scene.yaml");
}

TEST(CliErrors, AbsurdCageCoordinateFailsCheckAtTheNumber) {
  TempDir dir;
  const std::string scene = small_scene(dir, "[[8, 8], [1e308, 8], [48, 56]]");
  for (const std::string command : {"check ", "render "}) {
    expect_usage_error(command + scene, dir,
                       scene +
                           ":3:17: error: cage[1][0]: 1e+308 is out of range (positions, offsets, "
                           "radii and scale factors must be within ±1e+06)\n");
  }
}

TEST(CliErrors, SingleFileOutputForSeveralFramesIsAnErrorAtOutputPath) {
  TempDir dir;
  const std::string scene = small_scene(dir, "[[8, 8], [88, 8], [48, 56]]", "out/f.png");
  const std::string expected = scene + ":9:16: error: output.path: '" + dir.file("out/f.png") +
                               "' has no frame number placeholder (# or %04d), but 3 frames are "
                               "rendered\n";
  expect_usage_error("check " + scene, dir, expected);
  expect_usage_error("render " + scene, dir, expected);
  // A chunk of one frame is refused too (its siblings would share the file); one frame is fine.
  expect_usage_error("render " + scene + " --chunk 1/3", dir, expected);
  EXPECT_EQ(run("render " + scene + " -q --frames 2", dir).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir.file("out/f.png")));
  // The same problem from the flag names the flag.
  expect_usage_error("render " + scene + " -o " + dir.file("x.png"), dir,
                     "morphox: error: --output '" + dir.file("x.png") +
                         "' has no frame number placeholder (# or %04d), but 3 frames are "
                         "rendered\n");
}

TEST(CliErrors, OutputFolderThatCannotBeCreatedFailsCheckBeforeAnythingIsPrepared) {
  TempDir dir;
  std::ofstream(dir.file("blocker")) << "a file where a folder should be\n";
  const std::string scene =
      small_scene(dir, "[[8, 8], [88, 8], [48, 56]]", "blocker/frames/f.####.png");
  const std::string expected = scene + ":9:16: error: output.path: '" +
                               dir.file("blocker/frames/f.####.png") + "' needs folder '" +
                               dir.file("blocker/frames") + "', but '" + dir.file("blocker") +
                               "' is not a folder\n";
  expect_usage_error("check " + scene, dir, expected);
  expect_usage_error("render " + scene, dir, expected);
  expect_usage_error("render " + scene + " -o " + dir.file("blocker/g.####.png"), dir,
                     "morphox: error: --output '" + dir.file("blocker/g.####.png") +
                         "' writes into '" + dir.file("blocker") + "', which is not a folder\n");
  EXPECT_FALSE(fs::exists(dir.file("blocker/frames")));
}

// A failure only the render can meet (here a folder where frame 2's file should go) names the
// scene, the frame and its file, exit 1; the frames before it are complete.
TEST(CliErrors, FrameWriteFailureNamesSceneFrameAndPath) {
  TempDir dir;
  const std::string scene = small_scene(dir);
  fs::create_directories(dir.file("out/f.0002.png/inside"));
  const CommandResult r = run("render " + scene + " -q --overwrite --threads 1", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string start =
      "morphox: error: rendering '" + scene + "': frame 2 ('" + dir.file("out/f.0002.png") + "'): ";
  EXPECT_EQ(r.err.rfind(start, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliErrors, CommandLineMistakesNameTheFlag) {
  TempDir dir;
  const std::string scene = small_scene(dir);
  struct Case {
    std::string args;
    std::string flag;
  };
  const Case cases[] = {
      {"render " + scene + " --frames 3-x", "--frames"},
      {"render " + scene + " --chunk 3/2", "--chunk"},
      {"render " + scene + " --threads -2", "--threads"},
      {"render " + scene + " --progress sometimes", "--progress"},
      {"render " + scene + " --set coordinates.method=bogus", "--set coordinates.method=bogus"},
      {"render " + scene + " -o out/f.####.bmp", "--output"},
      {"coords --method mean-value --cage " + dir.file("missing.txt"), "missing.txt"},
      {"render " + scene + " --overwrite --skip-existing", "--skip-existing"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(CliErrors, PointFileErrorsHaveLineAndColumn) {
  TempDir dir;
  std::ofstream(dir.file("cage.txt")) << "0 0\n10 0\n  10 ten\n";
  const CommandResult r = run("coords --method mean-value --cage " + dir.file("cage.txt"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, dir.file("cage.txt") + ":3:3: error: expected two finite numbers \"x y\"\n");
}

}  // namespace
}  // namespace morphox
