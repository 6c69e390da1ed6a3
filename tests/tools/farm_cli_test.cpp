// End-to-end tests of farm rendering: chunks, resume, refusal, progress lines, --set,
// --dry-run, check --json, the coordinate cache from the command line, and SIGTERM.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::files_in;
using testing::lines_of;
using testing::slurp;
using testing::TempDir;

CommandResult run(const std::string& args, const TempDir& dir, const std::string& env = "") {
  return testing::run_cli(args, dir, "", env);
}

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

TEST(FarmCli, ChunksTogetherAreByteIdenticalToOneRender) {
  TempDir dir;
  ASSERT_EQ(run("render " + kStar + " --frames 1-10 -o " + dir.file("whole/s.####.png") +
                    " --progress none",
                dir)
                .exit_code,
            0);
  for (int k = 1; k <= 4; ++k) {
    const CommandResult r = run("render " + kStar + " --frames 1-10 --chunk " + std::to_string(k) +
                                    "/4 -o " + dir.file("chunks/s.####.png") + " --progress lines",
                                dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // 10 frames in 4 chunks: 3 3 2 2.
    EXPECT_EQ(lines_of(r.out).size(), k <= 2 ? 3u : 2u) << r.out;
  }
  const auto names = files_in(dir.path() / "whole");
  ASSERT_EQ(names.size(), 10u);
  EXPECT_EQ(files_in(dir.path() / "chunks"), names);
  for (const std::string& n : names) {
    EXPECT_EQ(slurp(dir.file("chunks/" + n)), slurp(dir.file("whole/" + n))) << n;
  }
}

TEST(FarmCli, SlurmEnvironmentPicksTheChunk) {
  TempDir dir;
  const CommandResult r =
      run("render " + kStar + " --frames-from-env slurm --dry-run -o " + dir.file("s.####.png"),
          dir, "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_EQ(lines.front(), "13 " + dir.file("s.0013.png"));
  EXPECT_EQ(lines.back(), "24 " + dir.file("s.0024.png"));
  const CommandResult outside =
      run("render " + kStar + " --frames-from-env slurm --dry-run -o " + dir.file("s.####.png"),
          dir, "env -u SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.err.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << outside.err;
}

TEST(FarmCli, EmptyChunkRendersNothingAndSucceeds) {
  TempDir dir;
  const CommandResult r =
      run("render " + kStar + " --frames 1-3 --chunk 5/5 -o " + dir.file("s.####.png"), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("chunk 5/5 of 3 frames is empty"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(dir.path()).size() == 2u);  // stdout.txt, stderr.txt
}

TEST(FarmCli, InvalidFrameSpecsAndChunksExit2NamingTheText) {
  TempDir dir;
  for (const char* spec : {"1-", "a", "1-10x0", "1-10x-2", "1,,2", "5-1x", "1..4", "1:10", "x3"}) {
    const CommandResult r = run(
        "render " + kStar + " --dry-run -o " + dir.file("s.####.png") + " --frames '" + spec + "'",
        dir);
    EXPECT_EQ(r.exit_code, 2) << spec;
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  }
  // The offending item is quoted.
  const CommandResult item =
      run("render " + kStar + " --dry-run -o " + dir.file("s.####.png") + " --frames 1-4,7-x", dir);
  EXPECT_NE(item.err.find("'7-x'"), std::string::npos) << item.err;
  const CommandResult chunk =
      run("render " + kStar + " --dry-run -o " + dir.file("s.####.png") + " --chunk 0/3", dir);
  EXPECT_EQ(chunk.exit_code, 2);
  EXPECT_NE(chunk.err.find("'0/3'"), std::string::npos) << chunk.err;
  const CommandResult both = run("render " + kStar + " --chunk 1/2 --frames-from-env slurm", dir);
  EXPECT_EQ(both.exit_code, 2);
}

TEST(FarmCli, SkipExistingResumesAndRefusalNamesTheFile) {
  TempDir dir;
  const std::string base =
      "render " + kStar + " --frames 1-6 -o " + dir.file("s.####.png") + " --progress lines";
  ASSERT_EQ(run("render " + kStar + " --frames 2,5 -o " + dir.file("s.####.png"), dir).exit_code,
            0);
  const std::string frame2 = slurp(dir.file("s.0002.png"));
  // Default: refuse, exit 2, name a file and both ways out; nothing written.
  const CommandResult refused = run(base, dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("s.0002.png' exists (2 of 6 frames)"), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("--skip-existing"), std::string::npos);
  // The whole message, worded by the CLI from the library's typed refusal.
  EXPECT_EQ(refused.err, "morphox: error: '" + dir.file("s.0002.png") +
                             "' exists (2 of 6 frames); pass --overwrite to replace or "
                             "--skip-existing to resume\n");
  EXPECT_FALSE(fs::exists(dir.file("s.0001.png")));
  // Resume: the two existing frames are skipped, the other four rendered.
  const CommandResult resumed = run(base + " --skip-existing", dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("4 frame(s) written, 2 skipped (existing)"), std::string::npos)
      << resumed.err;
  EXPECT_EQ(lines_of(resumed.out).size(), 6u);  // skipped frames count towards progress
  EXPECT_EQ(files_in(dir.path()).size(), 6u + 2u);
  EXPECT_EQ(slurp(dir.file("s.0002.png")), frame2);
  // --overwrite and --skip-existing together are a usage error.
  EXPECT_EQ(run(base + " --skip-existing --overwrite", dir).exit_code, 2);
}

TEST(FarmCli, ProgressLinesForFarmParsers) {
  TempDir dir;
  const CommandResult r = run("render " + kStar + " --frames 1-4 -o " + dir.file("a.####.png") +
                                  " --progress lines --threads 1",
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 4u);
  // Serial: frames finish in order.
  EXPECT_EQ(lines[0], "ALF_PROGRESS 25% | Progress: 25% | frame 1 (1 of 4)");
  EXPECT_EQ(lines[3], "ALF_PROGRESS 100% | Progress: 100% | frame 4 (4 of 4)");
  // Summary on stderr: frames, seconds, frames per second.
  EXPECT_NE(r.err.find("morphox: 4 frame(s) written in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" frames/s) to "), std::string::npos) << r.err;

  const CommandResult openjd =
      run("render " + kStar + " --frames 1-4 -o " + dir.file("b.####.png") +
              " --progress lines --progress-format openjd",
          dir);
  ASSERT_EQ(openjd.exit_code, 0) << openjd.err;
  EXPECT_EQ(lines_of(openjd.out),
            (std::vector<std::string>{"openjd_progress: 25.0", "openjd_progress: 50.0",
                                      "openjd_progress: 75.0", "openjd_progress: 100.0"}));
  // Inside an OpenJD session the format is picked automatically.
  const CommandResult session =
      run("render " + kStar + " --frames 1 -o " + dir.file("c.####.png") + " --progress lines", dir,
          "OPENJD_SESSION_WORKING_DIR=/tmp");
  EXPECT_EQ(session.out, "openjd_progress: 100.0\n");

  const CommandResult quiet =
      run("render " + kStar + " --frames 1-2 -o " + dir.file("d.####.png") + " -q", dir);
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");

  const CommandResult verbose =
      run("render " + kStar + " --frames 1-2 -o " + dir.file("e.####.png") + " --progress lines -v",
          dir);
  for (const std::string& line : lines_of(verbose.out)) {
    EXPECT_EQ(line.back(), 's') << line;  // "... (1 of 2) | 0.031 s"
  }
  EXPECT_NE(verbose.err.find("prepared in"), std::string::npos) << verbose.err;
}

TEST(FarmCli, DryRunPrintsFramesAndPathsAndWritesNothing) {
  TempDir dir;
  std::ofstream(dir.file("s.0003.png")) << "x";
  const CommandResult r =
      run("render " + kStar + " --frames 1-5x2 --dry-run -o " + dir.file("s.####.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_of(r.out), (std::vector<std::string>{"1 " + dir.file("s.0001.png"),
                                                       "3 " + dir.file("s.0003.png") + " exists",
                                                       "5 " + dir.file("s.0005.png")}));
  EXPECT_EQ(files_in(dir.path()).size(), 3u);  // s.0003.png, stdout.txt, stderr.txt
}

TEST(FarmCli, SetOverridesSceneFieldsAndReportsItsErrors) {
  TempDir dir;
  const CommandResult r = run("render " + kStar + " --frames 5 --set timeline.frames=1-5" +
                                  " --set output.path=" + dir.file("o/x.####.exr") +
                                  " --set output.depth=half" + " --dry-run",
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "5 " + dir.file("o/x.0005.exr") + "\n");
  const CommandResult bad = run("check " + kStar + " --set coordinates.method=greeen", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err.rfind("--set coordinates.method=greeen: error: coordinates.method:", 0), 0u)
      << bad.err;
  const CommandResult path = run("render " + kStar + " --set timeline.keys[7].frame=1", dir);
  EXPECT_EQ(path.exit_code, 2);
  EXPECT_NE(path.err.find("has 2 item(s)"), std::string::npos) << path.err;
}

TEST(FarmCli, CheckJsonDescribesTheResolvedScene) {
  TempDir dir;
  const CommandResult r = run("check " + kStar + " --json --set coordinates.mesh.spacing=6", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* fragment :
       {"\"image\": {\"path\": ", "\"width\": 512, \"height\": 512}",
        "\"cage\": {\"vertices\": 40, \"points\": [[256, 55], ",
        "\"method\": \"mean-value\", \"mapping\": \"forward\", \"exterior\": \"clear\"",
        "\"mesh\": {\"spacing\": 6,", "\"fps\": [24, 1]", "\"compression\": \"1:paeth:rle\"",
        "\"frame_count\": 48", "\"first_frame\": 1, \"last_frame\": 48", "\"frames\": [1, 2, 3,",
        "\"pattern\": \"" MORPHOX_SOURCE_DIR "/examples/01_star_to_circle/out/star.####.png\"",
        "\"last\": \"" MORPHOX_SOURCE_DIR "/examples/01_star_to_circle/out/star.0048.png\""}) {
    EXPECT_NE(r.out.find(fragment), std::string::npos) << fragment << "\n" << r.out;
  }
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
}

TEST(FarmCli, CacheFolderIsFilledOnceAndHitAfterwards) {
  TempDir dir;
  const std::string args = "render " + kStar + " --frames 1-3 -v --progress none --cache " +
                           dir.file("cache") + " --overwrite -o ";
  const CommandResult first = run(args + dir.file("a/s.####.png"), dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("coordinate cache missing, stored"), std::string::npos) << first.err;
  const CommandResult second = run(args + dir.file("b/s.####.png"), dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.err.find("coordinate cache hit"), std::string::npos) << second.err;
  for (const char* f : {"s.0001.png", "s.0002.png", "s.0003.png"}) {
    EXPECT_EQ(slurp(dir.file(std::string("a/") + f)), slurp(dir.file(std::string("b/") + f)));
  }
  // A different mesh setting is a different entry.
  const CommandResult other =
      run(args + dir.file("c/s.####.png") + " --set coordinates.mesh.spacing=5", dir);
  EXPECT_NE(other.err.find("coordinate cache missing"), std::string::npos) << other.err;
  EXPECT_EQ(files_in(dir.path() / "cache").size(), 2u);
}

TEST(FarmCli, GreenPartialCageFromTheCacheIsByteIdenticalAndOpenEdgesAreInTheKey) {
  TempDir dir;
  const std::string green =
      std::string(MORPHOX_SOURCE_DIR) + "/examples/03_green_partial/scene.yaml";
  const std::string frames = " --frames 12,24 -v --progress none --overwrite -o ";
  const std::string cached = "render " + green + " --cache " + dir.file("cache") + frames;
  ASSERT_EQ(run("render " + green + frames + dir.file("plain/g.####.png"), dir).exit_code, 0);
  const CommandResult first = run(cached + dir.file("a/g.####.png"), dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.err.find("coordinate cache missing, stored"), std::string::npos) << first.err;
  const CommandResult second = run(cached + dir.file("b/g.####.png"), dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.err.find("coordinate cache hit"), std::string::npos) << second.err;
  for (const char* f : {"g.0012.png", "g.0024.png"}) {
    const std::string plain = slurp(dir.file(std::string("plain/") + f));
    ASSERT_FALSE(plain.empty()) << f;
    EXPECT_EQ(slurp(dir.file(std::string("a/") + f)), plain) << f;
    EXPECT_EQ(slurp(dir.file(std::string("b/") + f)), plain) << f;
  }
  // Closing the open edge, or another coordinate method, is another entry.
  const CommandResult closed =
      run(cached + dir.file("c/g.####.png") + " --set coordinates.green.open_edges=[]", dir);
  ASSERT_EQ(closed.exit_code, 0) << closed.err;
  EXPECT_NE(closed.err.find("coordinate cache missing"), std::string::npos) << closed.err;
  EXPECT_NE(slurp(dir.file("c/g.0024.png")), slurp(dir.file("plain/g.0024.png")));
  const CommandResult mvc =
      run(cached + dir.file("d/g.####.png") + " --set coordinates.method=mean-value" +
              " --set coordinates.green.open_edges=[]",
          dir);
  ASSERT_EQ(mvc.exit_code, 0) << mvc.err;
  EXPECT_NE(mvc.err.find("coordinate cache missing"), std::string::npos) << mvc.err;
  EXPECT_EQ(files_in(dir.path() / "cache").size(), 3u);
}

TEST(FarmCli, OverlappingRendersIntoOneFolderNeverLeaveACorruptFrame) {
  TempDir dir;
  ASSERT_EQ(run("render " + kStar + " --frames 1-12 -o " + dir.file("ref/s.####.png") + " -q", dir)
                .exit_code,
            0);
  // Two processes at once, overlapping on frames 5-8, both replacing what they find.
  const std::string common = std::string(MORPHOX_BINARY) + " render " + kStar +
                             " -q --overwrite -o " + dir.file("out/s.####.png");
  const std::string both = common + " --frames 1-8 & " + common + " --frames 5-12 & wait";
  ASSERT_EQ(std::system(("sh -c '" + both + "'").c_str()), 0);
  const auto names = files_in(dir.path() / "ref");
  EXPECT_EQ(files_in(dir.path() / "out"), names);  // no temp files left
  for (const std::string& n : names) {
    EXPECT_EQ(slurp(dir.file("out/" + n)), slurp(dir.file("ref/" + n))) << n;
  }
}

// A 1920×1080 source and a cage around most of it: frames take long enough that a render of
// many of them is certainly still running when the test's signal arrives.
std::string heavy_scene(const TempDir& dir) {
  write_frame(dir.file("big.png"), testing::pattern_image(1920, 1080), {});
  std::ofstream(dir.file("heavy.yaml"))
      << "morphox: 1\n"
         "image: big.png\n"
         "cage: [[100, 100], [960, 60], [1820, 100], [1860, 540], [1820, 980], [960, 1020],\n"
         "       [100, 980], [60, 540]]\n"
         "coordinates: {method: mean-value, exterior: deform}\n"
         "timeline:\n"
         "  frames: 1-400\n"
         "  keys:\n"
         "    - {frame: 1, pose: rest}\n"
         "    - {frame: 400, pose: {from: rest, rotate: {degrees: 40}}}\n"
         "output: {path: out/h.####.png}\n";
  return dir.file("heavy.yaml");
}

TEST(FarmCli, SigtermMidRenderLeavesOnlyCompleteFramesAndExits143) {
  TempDir dir;
  const std::string scene = heavy_scene(dir);
  int out_fd = -1;
  const pid_t pid =
      testing::spawn_cli({"render", scene, "--progress", "lines", "--threads", "2"}, out_fd);
  ASSERT_GT(pid, 0);
  // Wait for the first finished frame, then send SIGTERM while the rest are in flight.
  std::string out;
  testing::read_output(out_fd, out, true);
  ASSERT_NE(out.find("ALF_PROGRESS"), std::string::npos) << out;
  ::kill(pid, SIGTERM);
  testing::read_output(out_fd, out, false);
  ::close(out_fd);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);

  // Only final names remain, no temp files; fewer than all frames; each reported frame exists.
  const std::vector<std::string> names = files_in(dir.path() / "out");
  ASSERT_FALSE(names.empty());
  EXPECT_LT(names.size(), 400u);
  std::string frame_list;
  for (const std::string& n : names) {
    EXPECT_EQ(n.find(".tmp-"), std::string::npos) << n;
    ASSERT_EQ(n.size(), std::string("h.0001.png").size()) << n;
    if (!frame_list.empty()) frame_list += ',';
    frame_list += std::to_string(std::stoi(n.substr(2, 4)));
  }
  EXPECT_EQ(lines_of(out).size(), names.size()) << out;
  // Every frame left behind is complete: byte-identical to a fresh render of that frame.
  const CommandResult again =
      run("render " + scene + " -q --frames " + frame_list + " -o " + dir.file("check/h.####.png"),
          dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  for (const std::string& n : names) {
    EXPECT_EQ(slurp(dir.file("out/" + n)), slurp(dir.file("check/" + n))) << n;
  }
}

}  // namespace
}  // namespace morphox
