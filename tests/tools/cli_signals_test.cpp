// SIGTERM and SIGINT in every long phase of a real `morphox` (docs/reliability.md, "Interrupted
// and concurrent renders"): each test runs a scene large enough to be in its phase when the
// signal arrives, finds that phase from the steps `-v` prints (`morphox: at T s: STEP`), and
// checks the exit code (143 / 130), the time from the signal to the exit (≤ 2 s, not timed
// under the sanitizers), that no temp file or partial output is left and that the coordinate
// cache stays valid. The library stops itself in every phase but Eigen's numeric factorization
// (and CGAL's seed insertion), where the watchdog ends the program a second after the signal.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "renderer/image/image_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::TempDir;

// What an interrupted run did.
struct Interrupted {
  int exit_code = -1;    ///< -1: it did not exit normally (or never reached the step)
  double seconds = 0.0;  ///< from the signal to the exit
  std::string step;      ///< the last step it announced before the signal
  std::string output;    ///< its standard output and error
  bool by_watchdog() const { return output.find("after the signal; stopped") != std::string::npos; }
};

// The step of the last `morphox: at T s: STEP` line of `output`.
std::string last_step(const std::string& output) {
  const std::size_t at = output.rfind("morphox: at ");
  if (at == std::string::npos) return "";
  const std::size_t start = output.find(" s: ", at);
  const std::size_t end = output.find('\n', at);
  if (start == std::string::npos || end == std::string::npos) return "";
  return output.substr(start + 4, end - start - 4);
}

// Appends what `fd` has to `out`: until it closes (`blocking`), or what is there now.
void drain(int fd, std::string& out, bool blocking) {
  const int flags = ::fcntl(fd, F_GETFL);
  ::fcntl(fd, F_SETFL, blocking ? flags & ~O_NONBLOCK : flags | O_NONBLOCK);
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    out.append(buffer, std::size_t(n));
  }
}

// Runs `morphox ARGS…` (which must print its steps), waits until it announces `step`, then
// `delay` seconds more, sends `signal` and waits for it to end.
Interrupted interrupt_in(const std::vector<std::string>& args, const std::string& step,
                         double delay, int signal = SIGTERM) {
  Interrupted r;
  int fd = -1;
  const pid_t pid = testing::spawn_cli(args, fd, /*with_stderr=*/true);
  if (pid <= 0) return r;
  const std::string marker = " s: " + step + "\n";
  char buffer[4096];
  while (r.output.find(marker) == std::string::npos) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) break;  // it ended before the step
    r.output.append(buffer, std::size_t(n));
  }
  const bool reached = r.output.find(marker) != std::string::npos;
  if (reached) {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    drain(fd, r.output, false);
    r.step = last_step(r.output);
  }
  ::kill(pid, signal);
  const Clock::time_point signalled = Clock::now();
  drain(fd, r.output, true);
  ::close(fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(Clock::now() - signalled).count();
  if (reached && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

// The files under `dir` (recursively) whose names are temp names (`….tmp-HOST-PID-….ext`).
std::vector<std::string> temp_files_under(const fs::path& dir) {
  std::vector<std::string> temps;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find(".tmp-") != std::string::npos) temps.push_back(it->path().string());
  }
  return temps;
}

// The checks every interrupted run shares: it was in `step` when the signal came, exited with
// the signal's code within 2 s, stopped by itself (`watchdog`: by the watchdog) and left no
// temp file under `dir`.
void expect_stopped(const Interrupted& r, const std::string& step, const TempDir& dir,
                    int signal = SIGTERM, bool watchdog = false) {
  EXPECT_EQ(r.step, step) << r.output;
  EXPECT_EQ(r.exit_code, 128 + signal) << r.output;
  if (!testing::kSanitized) {
    EXPECT_LE(r.seconds, 2.0) << step;
    // Under the sanitizers the polled work is many times slower: the watchdog may end it too.
    EXPECT_EQ(r.by_watchdog(), watchdog) << r.output;
  }
  EXPECT_TRUE(temp_files_under(dir.path()).empty()) << testing::files_in(dir.path()).size();
  ::testing::Test::RecordProperty(step, std::to_string(r.seconds) + " s");
}

// The images the scenes share, written once for the suite.
class CliSignals : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    images_ = fs::temp_directory_path() / ("morphox-test-CliSignals-" + std::to_string(::getpid()));
    fs::create_directories(images_);
    // 16-bit: twice the bytes to decode, which the reading test needs.
    write_frame(image("2k.png"), testing::pattern_image(2048, 1152),
                {.depth = OutputDepth::uint16, .fps = {24, 1}});
    write_frame(image("small.png"), testing::pattern_image(600, 500), {});
    write_frame(image("shape.png"),
                testing::alpha_image(3072, 3072, testing::blob(1536, 1536, 1100)), {});
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(images_, ec);
  }
  static std::string image(const std::string& name) { return (images_ / name).string(); }

  // A scene in `dir` on the shared image `source.image` (see SceneText), written to dir/out.
  struct SceneText {
    std::string image;
    std::string cage;
    std::string coordinates = "{}";
    std::string last_pose = "{from: rest, rotate: {degrees: 10}}";
    std::string timeline;  ///< more timeline fields, e.g. "interpolation: arap"
    std::string output = "{path: out/f.####.png}";
  };
  static std::string scene(const TempDir& dir, const SceneText& s) {
    const std::string path = dir.file("scene.yaml");
    std::ofstream(path) << "morphox: 1\nimage: " << image(s.image) << "\ncage: " << s.cage
                        << "\ncoordinates: " << s.coordinates << "\ntimeline:\n  frames: 1-8\n"
                        << (s.timeline.empty() ? "" : "  " + s.timeline + "\n")
                        << "  keys:\n    - {frame: 1, pose: rest}\n    - {frame: 8, pose: "
                        << s.last_pose << "}\noutput: " << s.output << "\n";
    return path;
  }

 private:
  static fs::path images_;
};

fs::path CliSignals::images_;

// Around the whole 2048 × 1152 image.
const std::string kFrameCage = "[[10, 10], [2038, 10], [2038, 1142], [10, 1142]]";

// A wobbly ellipse of `n` vertices around (cx, cy) with radii (rx, ry), as a YAML list.
std::string ellipse(int n, double cx, double cy, double rx, double ry) {
  std::string text = "[";
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.141592653589793 * i / n;
    const double r = 1.0 + 0.05 * std::sin(7.0 * a);
    text += (i ? ", [" : "[") + std::to_string(cx + rx * r * std::cos(a)) + ", " +
            std::to_string(cy + ry * r * std::sin(a)) + "]";
  }
  return text + "]";
}

TEST_F(CliSignals, TracingACageStopsOnSigintLeavingNoCageFile) {
  TempDir dir;
  const Interrupted r = interrupt_in(
      {"cage", image("shape.png"), "--vertices", "16", "-v", "-o", dir.file("cage.txt")}, "tracing",
      0.05, SIGINT);
  expect_stopped(r, "tracing", dir, SIGINT);
  EXPECT_FALSE(fs::exists(dir.file("cage.txt")));
}

TEST_F(CliSignals, TracingASceneCageStops) {
  TempDir dir;
  const std::string path = scene(dir, {.image = "shape.png", .cage = "{trace: {vertices: 16}}"});
  // Its own trace cache, empty: the cage is traced, not read.
  const Interrupted r =
      interrupt_in({"render", path, "-v", "--cache", dir.file("cache")}, "tracing", 0.05);
  expect_stopped(r, "tracing", dir);
  EXPECT_TRUE(testing::files_in(dir.path() / "out").empty());
}

TEST_F(CliSignals, ReadingTheImageStops) {
  TempDir dir;
  const std::string path = scene(dir, {.image = "2k.png", .cage = kFrameCage});
  const Interrupted r = interrupt_in({"render", path, "-v"}, "reading image", 0.05);
  expect_stopped(r, "reading image", dir);
}

// The mesh of a 2,000-vertex ellipse on 600 × 500 (its size field and its checks evaluate the
// coordinates of every vertex, seconds each): in its size field and in its first refinement
// round (the triangulation between is mostly CGAL's, which cannot be interrupted).
TEST_F(CliSignals, MeshBuildStopsInItsSteps) {
  for (const char* step : {"mesh: size field", "mesh: refinement round 1"}) {
    TempDir dir;
    const std::string path = scene(
        dir,
        {.image = "small.png", .cage = ellipse(2000, 300, 250, 280, 230), .coordinates = "{}"});
    const Interrupted r = interrupt_in({"render", path, "-v"}, step, 0.1);
    expect_stopped(r, step, dir);
  }
}

TEST_F(CliSignals, CoordinatesStop) {
  TempDir dir;
  // Green coordinates of a 512-vertex cage at every vertex of a fine mesh, no pose basis (arap).
  const std::string path = scene(dir, {.image = "2k.png",
                                       .cage = ellipse(512, 1024, 576, 960, 540),
                                       .coordinates = "{method: green, mesh: {spacing: 4}}",
                                       .timeline = "interpolation: arap"});
  const Interrupted r = interrupt_in({"render", path, "-v"}, "coordinates", 0.1);
  expect_stopped(r, "coordinates", dir);
}

// Eigen's numeric factorization cannot be interrupted: the watchdog removes the temp files and
// ends the program a second after the signal.
TEST_F(CliSignals, HarmonicFactorizationIsEndedByTheWatchdog) {
  TempDir dir;
  const std::string path = scene(dir, {.image = "2k.png",
                                       .cage = ellipse(32, 1024, 576, 960, 540),
                                       .coordinates = "{method: harmonic, mesh: {spacing: 2.5}}"});
  const Interrupted r = interrupt_in({"render", path, "-v"}, "harmonic factorization", 0.2);
  expect_stopped(r, "harmonic factorization", dir, SIGTERM, /*watchdog=*/true);
  EXPECT_NE(r.output.find("still in 'harmonic factorization'"), std::string::npos) << r.output;
}

// A coordinate-form table of some 80 MB: cancelled while it is stored, the cache folder is left
// empty (no entry, no temp file); stored whole by a second run, then cancelled while it is
// loaded, the entry is left as it was.
TEST_F(CliSignals, CacheStoreAndLoadStopLeavingTheCacheValid) {
  TempDir dir;
  const std::string path = scene(dir, {.image = "2k.png",
                                       .cage = ellipse(256, 1024, 576, 960, 540),
                                       .coordinates = "{method: mean-value, mesh: {spacing: 8}}",
                                       .timeline = "interpolation: arap"});
  const std::string cache = dir.file("cache");
  const Interrupted store =
      interrupt_in({"render", path, "-v", "--cache", cache}, "coordinate cache store", 0.05);
  expect_stopped(store, "coordinate cache store", dir);
  EXPECT_TRUE(testing::files_in(cache).empty());

  const testing::CommandResult whole =
      testing::run_cli("render " + path + " -v --frames 1 --cache " + cache, dir);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::vector<std::string> entries = testing::files_in(cache);
  ASSERT_EQ(entries.size(), 1u);
  const std::string entry = testing::slurp(cache + "/" + entries[0]);
  const Interrupted load = interrupt_in({"render", path, "-v", "--overwrite", "--cache", cache},
                                        "coordinate cache load", 0.05);
  expect_stopped(load, "coordinate cache load", dir);
  EXPECT_EQ(testing::files_in(cache), entries);
  EXPECT_EQ(testing::slurp(cache + "/" + entries[0]), entry);
}

// 2K frames written as 16-bit PNG: rendered band by band and encoded row by row, each polling.
// Only complete frames stay (FarmCli.SigtermMidRenderLeavesOnlyCompleteFramesAndExits143
// checks their bytes).
TEST_F(CliSignals, FramesAndTheirEncodingStop) {
  TempDir dir;
  const std::string path = scene(
      dir, {.image = "2k.png", .cage = kFrameCage, .output = "{path: out/f.####.png, depth: 16}"});
  const Interrupted r = interrupt_in({"render", path, "-v", "--threads", "2"}, "frames", 0.5);
  expect_stopped(r, "frames", dir);
  for (const std::string& name : testing::files_in(dir.path() / "out")) {
    EXPECT_EQ(name.size(), std::string("f.0001.png").size()) << name;
  }
}

}  // namespace
}  // namespace morphox
