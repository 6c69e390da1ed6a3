// A disk that fills while a frame is written: exit 1 with a message naming the frame's path,
// no partial or temp file, earlier frames intact, and `--skip-existing` afterwards completes
// the sequence byte-identically. Two ways to run out of room: RLIMIT_FSIZE with SIGXFSZ
// ignored (write() then fails with EFBIG; needs no privileges, so it runs everywhere), and a
// small tmpfs (ENOSPC; needs root and mount, skipped where unavailable).

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_support.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::slurp;
using testing::TempDir;

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

std::string render_args(const std::string& frames, const std::string& pattern,
                        const std::string& extra = "") {
  return "render " + kStar + " --frames " + frames + " --progress none -q " + extra + " -o " +
         pattern;
}

// Names in `dir` other than the frames `expected` (temp files, partial frames).
std::vector<std::string> debris(const std::string& dir, const std::vector<std::string>& expected) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) found.push_back(name);
  }
  return found;
}

std::vector<std::string> frame_names(const std::string& ext, int first, int last) {
  std::vector<std::string> names;
  for (int f = first; f <= last; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "f.%04d%s", f, ext.c_str());
    names.push_back(name);
  }
  return names;
}

// Renders frames 1-2, then 1-4 with --skip-existing under a file-size limit smaller than any
// frame, then 1-4 again without the limit; compares with a render that never failed.
void check_size_limited_sequence(const std::string& ext, const std::string& extra) {
  TempDir dir;
  const std::string ref = dir.file("ref"), out = dir.file("out");
  fs::create_directories(ref);
  fs::create_directories(out);
  ASSERT_EQ(testing::run_cli(render_args("1-4", ref + "/f.####" + ext, extra), dir).exit_code, 0);
  ASSERT_EQ(testing::run_cli(render_args("1-2", out + "/f.####" + ext, extra), dir).exit_code, 0);
  const std::vector<std::string> early = frame_names(ext, 1, 2);
  const std::uintmax_t limit = fs::file_size(ref + "/" + frame_names(ext, 3, 3)[0]) - 1;

  const CommandResult full =
      testing::run_cli(render_args("1-4", out + "/f.####" + ext, extra + " --skip-existing"), dir,
                       "", "trap '' XFSZ; prlimit --fsize=" + std::to_string(limit));
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find(": cannot write '" + out + "/f.000"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("frame "), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
  EXPECT_TRUE(debris(out, early).empty()) << debris(out, early)[0];
  for (const std::string& name : early) {
    EXPECT_TRUE(slurp(out + "/" + name) == slurp(ref + "/" + name)) << name;
  }

  const CommandResult resumed =
      testing::run_cli(render_args("1-4", out + "/f.####" + ext, extra + " --skip-existing"), dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const std::string& name : frame_names(ext, 1, 4)) {
    EXPECT_TRUE(slurp(out + "/" + name) == slurp(ref + "/" + name)) << name;
  }
  EXPECT_TRUE(debris(out, frame_names(ext, 1, 4)).empty());
}

TEST(DiskFull, FileSizeLimitWhileWritingPngFrames) {
  check_size_limited_sequence(".png", "");
}

TEST(DiskFull, FileSizeLimitWhileWritingExrFramesWithPasses) {
  check_size_limited_sequence(
      ".exr",
      "--set output.path=o/f.####.exr --set output.depth=half --set output.passes=[rgba,st]");
}

TEST(DiskFull, FullTmpfsThenRoomAgain) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  TempDir dir;
  const std::string ref = dir.file("ref"), out = dir.file("small");
  fs::create_directories(ref);
  fs::create_directories(out);
  ASSERT_EQ(testing::run_cli(render_args("1-12", ref + "/f.####.png"), dir).exit_code, 0);
  // Room for a few of the 12 frames (23–60 KB each).
  if (std::system(("mount -t tmpfs -o size=160k tmpfs " + out + " 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "mount -t tmpfs is not allowed here";
  }
  struct Unmount {
    std::string dir;
    ~Unmount() { [[maybe_unused]] int r = std::system(("umount " + dir).c_str()); }
  } unmount{out};
  const CommandResult full = testing::run_cli(render_args("1-12", out + "/f.####.png"), dir);
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  int written = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find("tmp"), std::string::npos) << "temp file left: " << name;
    EXPECT_TRUE(slurp(entry.path().string()) == slurp(ref + "/" + name)) << name;
    ++written;
  }
  EXPECT_LT(written, 12);
  ASSERT_EQ(std::system(("mount -o remount,size=4m " + out).c_str()), 0);
  const CommandResult resumed =
      testing::run_cli(render_args("1-12", out + "/f.####.png", "--skip-existing"), dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const std::string& name : frame_names(".png", 1, 12)) {
    EXPECT_TRUE(slurp(out + "/" + name) == slurp(ref + "/" + name)) << name;
  }
}

}  // namespace
}  // namespace morphox
