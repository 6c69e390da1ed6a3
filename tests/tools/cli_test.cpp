// End-to-end tests of the morphox command line.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::slurp;
using testing::TempDir;

CommandResult run(const std::string& args, const TempDir& dir, const std::string& stdin_text = "") {
  return testing::run_cli(args, dir, stdin_text);
}

const std::string kExamples = std::string(MORPHOX_SOURCE_DIR) + "/examples";
const std::string kStar = kExamples + "/01_star_to_circle/scene.yaml";

TEST(Cli, RendersTheStarExample) {
  TempDir dir;
  const CommandResult r = run(
      "render " + kStar + " --frames 1,24,48 -o " + dir.file("star.####.png") + " --progress lines",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"star.0001.png", "star.0024.png", "star.0048.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  }
  EXPECT_NE(r.out.find("ALF_PROGRESS 100% | Progress: 100% | frame"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(3 of 3)"), std::string::npos);
}

TEST(Cli, RenderRefusesToOverwriteAndRerunsAreByteIdentical) {
  TempDir dir;
  const std::string args =
      "render " + kStar + " --frames 48 -o " + dir.file("s.####.exr") + " --progress none";
  ASSERT_EQ(run(args, dir).exit_code, 0);
  const std::string first = slurp(dir.file("s.0048.exr"));
  const CommandResult refused = run(args, dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--overwrite"), std::string::npos) << refused.err;
  ASSERT_EQ(run(args + " --overwrite --threads 1", dir).exit_code, 0);
  EXPECT_EQ(slurp(dir.file("s.0048.exr")), first);
}

TEST(Cli, CheckReportsEveryErrorWithItsPositionAndExits2) {
  TempDir dir;
  std::ofstream(dir.file("broken.yaml")) << "morphox: 1\n"
                                            "image: missing.png\n"
                                            "cage: [[0, 0], [10, 0], [0, 10]]\n"
                                            "colour: red\n"
                                            "timeline:\n"
                                            "  fps: fast\n";
  const CommandResult r = run("check " + dir.file("broken.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.yaml:4:1: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("broken.yaml:6:8: error:"), std::string::npos) << r.err;
}

TEST(Cli, MissingImageIsASceneErrorAtImage) {
  TempDir dir;
  std::ofstream(dir.file("scene.yaml")) << "morphox: 1\n"
                                           "image: missing.png\n"
                                           "cage: [[0, 0], [10, 0], [0, 10]]\n"
                                           "output: {path: out.#.png}\n";
  const CommandResult check = run("check " + dir.file("scene.yaml"), dir);
  EXPECT_EQ(check.exit_code, 2);
  EXPECT_NE(check.err.find("scene.yaml:2:8: error: cannot read image"), std::string::npos)
      << check.err;
  const CommandResult render = run("render " + dir.file("scene.yaml"), dir);
  EXPECT_EQ(render.exit_code, 2);
  EXPECT_NE(render.err.find("scene.yaml:2:8: error:"), std::string::npos) << render.err;
}

TEST(Cli, CheckReadsTheSceneFromStandardInput) {
  TempDir dir;
  const std::string scene = "morphox: 1\nimage: " + kExamples +
                            "/01_star_to_circle/star.png\n"
                            "cage: [[100, 100], [400, 100], [250, 400]]\n";
  const CommandResult r = run("check -", dir, scene);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("512x512"), std::string::npos) << r.out;
}

TEST(Cli, CoordsPrintsMeanValueCoordinatesPerPoint) {
  TempDir dir;
  std::ofstream(dir.file("cage.txt")) << "# unit square\n0 0\n1 0\n1 1\n0 1\n";
  const CommandResult r =
      run("coords --method mean-value --cage " + dir.file("cage.txt"), dir, "0.5 0.5\n0.25 0.5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream values(r.out);
  const double expected[8] = {0.25, 0.25, 0.25, 0.25, 0.375, 0.125, 0.125, 0.375};
  for (double e : expected) {
    double v = -1;
    values >> v;
    EXPECT_NEAR(v, e, 1e-15);
  }
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2);
  const CommandResult bad =
      run("coords --method mean-value --cage " + dir.file("cage.txt"), dir, "1 x\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("<stdin>:1:"), std::string::npos) << bad.err;
}

TEST(Cli, PosesPrintsOneLinePerFrame) {
  TempDir dir;
  const CommandResult r = run("poses " + kStar + " --frames 1,48", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    int frame;
    fields >> frame;
    double v;
    int values = 0;
    while (fields >> v) ++values;
    EXPECT_EQ(values, 80) << line;  // 40 vertices × (x, y)
    EXPECT_EQ(frame, count == 0 ? 1 : 48);
    ++count;
  }
  EXPECT_EQ(count, 2);
}

TEST(Cli, PosesCoordsAndFieldsTakeSetOverridesLikeRender) {
  TempDir dir;
  const CommandResult moved = run("poses " + kStar + " --frames 1 --set 'cage[0]=[7, 9]'", dir);
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  EXPECT_EQ(moved.out.rfind("1 7 9 ", 0), 0u) << moved.out;  // frame 1 is the rest pose
  const CommandResult plain = run("poses " + kStar + " --frames 1", dir);
  EXPECT_EQ(plain.out.rfind("1 7 9 ", 0), std::string::npos) << plain.out;
  const CommandResult bad = run("poses " + kStar + " --set coordinates.method=greeen", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("--set coordinates.method=greeen: error: coordinates.method:", 0), 0u)
      << bad.err;

  // coords: closing the partial cage's open edge makes (200, 120) an outside point (Σφ = 0).
  const std::string partial = kExamples + "/03_green_partial/scene.yaml";
  auto phi_sum = [&](const std::string& extra) {
    const CommandResult r =
        run("coords --method green --scene " + partial + extra, dir, "200 120\n");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::istringstream in(r.out);
    double sum = 0.0, v = 0.0;
    for (int i = 0; i < 6 && in >> v; ++i) sum += v;
    return sum;
  };
  EXPECT_NEAR(phi_sum(""), 1.0, 1e-12);
  EXPECT_NEAR(phi_sum(" --set coordinates.green.open_edges=[]"), 0.0, 1e-12);
  std::ofstream(dir.file("cage.txt")) << "0 0\n1 0\n1 1\n";
  EXPECT_EQ(run("coords --method mean-value --cage " + dir.file("cage.txt") +
                    " --set coordinates.mesh.spacing=4",
                dir, "0.2 0.2\n")
                .exit_code,
            2);  // --set needs --scene

  // fields: the star's coordinate fields as harmonic ones are other images.
  const std::string sheet = dir.file("sheet.png");
  ASSERT_EQ(run("fields " + kStar + " --scale 0.125 --sheet -o " + sheet, dir).exit_code, 0);
  const std::string mean_value = slurp(sheet);
  ASSERT_FALSE(mean_value.empty());
  ASSERT_EQ(run("fields " + kStar + " --scale 0.125 --sheet -o " + sheet +
                    " --set coordinates.method=harmonic --set coordinates.mesh.spacing=12",
                dir)
                .exit_code,
            0);
  EXPECT_NE(slurp(sheet), mean_value);
}

// The summary's trailing split, parsed back: frames' render + encode and prepare's phases each
// add up to the total the line claims (to the printed digits).
TEST(Cli, RenderSummarySplitAddsUpToItsTotals) {
  TempDir dir;
  const std::string cache = " --cache " + dir.file("cache");
  for (const char* run_args : {" --threads 1", " --threads 2 -v --overwrite"}) {
    const CommandResult r = run("render " + kStar + " --frames 1-5 -o " + dir.file("s.####.exr") +
                                    " --progress lines" + cache + run_args,
                                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The leading part, unchanged, then " to PATTERN; " and the split.
    const std::string to = " to " + dir.file("s.####.exr") + "; ";
    ASSERT_NE(r.err.find(to), std::string::npos) << r.err;
    const std::size_t start = r.err.find("morphox: 5 frame(s) written in ");
    ASSERT_NE(start, std::string::npos) << r.err;
    const std::string from = r.err.substr(start);
    const std::string text = from.substr(0, from.find('\n'));
    const std::string number = "([0-9.]+)", general = "([0-9.e+-]+)";
    const std::regex summary(
        "^morphox: 5 frame\\(s\\) written in " + general + " s \\(prepare " + general +
        " s, frames " + general + " s, " + general + " frames/s\\) to .*; render " + number +
        " s \\+ encode " + number + " s = " + number + " s over 5 frame\\(s\\), " + number +
        " s elapsed; prepare " + number + " s = trace " + number + " s \\+ image " + number +
        " s \\+ mesh " + number + " s \\+ coordinates " + number + " s \\+ cache load " + number +
        " s \\+ cache store " + number + " s \\+ other " + number + " s$");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(text, m, summary)) << text;
    auto at = [&](int i) { return std::stod(m[i].str()); };
    const double render = at(5), encode = at(6), frames_sum = at(7), elapsed = at(8);
    const double prepare = at(9), trace = at(10), image = at(11), mesh = at(12),
                 coordinates = at(13), load = at(14), store = at(15), other = at(16);
    // Each printed term is rounded to 1 ms: n terms differ from their total by < n × 0.5 ms.
    EXPECT_NEAR(render + encode, frames_sum, 1.5e-3) << r.err;
    EXPECT_NEAR(trace + image + mesh + coordinates + load + store + other, prepare, 4e-3) << r.err;
    EXPECT_EQ(trace, 0.0);              // the cage is typed in
    EXPECT_NEAR(prepare, at(2), 1e-3);  // the leading part's prepare and frames seconds
    EXPECT_NEAR(elapsed, at(3), 1e-3);
    EXPECT_GT(render, 0.0);
    EXPECT_GT(encode, 0.0);
    EXPECT_GT(image, 0.0);
    if (std::string(run_args) == " --threads 1") {
      // First run: the cache is missing, so the mesh and table are built and stored; one
      // thread, so the frames' summed time fits in the elapsed time.
      EXPECT_GT(mesh, 0.0);
      EXPECT_GT(store, 0.0);
      EXPECT_LE(frames_sum, elapsed + 1.5e-3);
    } else {
      EXPECT_EQ(mesh, 0.0);  // cache hit
      EXPECT_EQ(coordinates, 0.0);
      EXPECT_GT(load, 0.0);
    }
    if (std::string(run_args).find("-v") == std::string::npos) continue;
    // -v: every progress line ends with the frame's seconds, then render and encode.
    const std::regex line("\\(([0-9]) of 5\\) \\| " + number + " s \\| render " + number +
                          " s, encode " + number + " s$");
    for (const std::string& l : testing::lines_of(r.out)) {
      std::smatch f;
      ASSERT_TRUE(std::regex_search(l, f, line)) << l;
      // Three terms printed to 1 ms: they differ by < 3 × 0.5 ms.
      EXPECT_NEAR(std::stod(f[3].str()) + std::stod(f[4].str()), std::stod(f[2].str()), 1.5e-3)
          << l;
    }
  }
}

TEST(Cli, UsageErrorsExitWith2) {
  TempDir dir;
  EXPECT_EQ(run("render", dir).exit_code, 2);
  EXPECT_EQ(run("frobnicate", dir).exit_code, 2);
  EXPECT_EQ(run("render " + kStar + " --frames 1-x", dir).exit_code, 2);
  EXPECT_EQ(
      run("render " + kStar + " -o " + dir.file("single.png") + " --frames 1-2", dir).exit_code, 2);
  EXPECT_EQ(run("--help", dir).exit_code, 0);
}

}  // namespace
}  // namespace morphox
