// A disk that fills while a frame is written: exit 1 with a message naming the frame's path,
// no partial or temp file, earlier frames intact, and `--skip-existing` afterwards completes
// the sequence byte-identically. Two ways to run out of room: RLIMIT_FSIZE with SIGXFSZ
// ignored (write() then fails with EFBIG; needs no privileges, so it runs everywhere), and a
// small tmpfs (ENOSPC; needs root and mount, skipped where unavailable).

#include <gtest/gtest.h>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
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

namespace OIIO = OIIO_NAMESPACE;

// A 64 × 64 plate of noise (frames of ≈ 16 KB that zlib cannot shrink) under a square cage that
// turns over 12 frames: every frame differs and takes milliseconds to prepare and render.
std::string noise_scene(const TempDir& dir) {
  std::vector<unsigned char> noise(64 * 64 * 4);
  std::uint32_t state = 12345;
  for (unsigned char& v : noise) {
    state = state * 1664525u + 1013904223u;
    v = static_cast<unsigned char>(state >> 24);
  }
  const std::string plate = dir.file("noise.png");
  auto out = OIIO::ImageOutput::create(plate);
  OIIO::ImageSpec spec(64, 64, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  EXPECT_TRUE(out && out->open(plate, spec) &&
              out->write_image(OIIO::TypeDesc::UINT8, noise.data()) && out->close());
  const std::string scene = dir.file("noise.yaml");
  std::ofstream(scene) << "morphox: 1\nimage: noise.png\n"
                          "cage: [[4, 4], [60, 4], [60, 60], [4, 60]]\n"
                          "timeline:\n  frames: 1-12\n  keys:\n    - {frame: 1, pose: rest}\n"
                          "    - frame: 12\n      pose: {from: rest, rotate: {degrees: 30}}\n";
  return scene;
}

std::string render_args(const std::string& scene, const std::string& frames,
                        const std::string& pattern, const std::string& extra = "") {
  return "render " + scene + " --frames " + frames + " --progress none -q " + extra + " -o " +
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

// With frames 1-2 in place, renders 1-4 with --skip-existing under a file-size limit smaller
// than frames 3 and 4, then 1-4 again without the limit; compares with a render that never
// failed.
void check_size_limited_sequence(const std::string& ext, const std::string& extra) {
  TempDir dir;
  const std::string scene = noise_scene(dir);
  const std::string ref = dir.file("ref"), out = dir.file("out");
  fs::create_directories(ref);
  fs::create_directories(out);
  ASSERT_EQ(
      testing::run_cli(render_args(scene, "1-4", ref + "/f.####" + ext, extra), dir).exit_code, 0);
  // Frames 1 and 2 written before the disk filled (a render's frames do not depend on which
  // others it renders).
  const std::vector<std::string> early = frame_names(ext, 1, 2);
  for (const std::string& name : early) fs::copy_file(ref + "/" + name, out + "/" + name);
  // One byte less than the smaller of frames 3 and 4: neither fits.
  const std::uintmax_t limit = std::min(fs::file_size(ref + "/" + frame_names(ext, 3, 3)[0]),
                                        fs::file_size(ref + "/" + frame_names(ext, 4, 4)[0])) -
                               1;

  const CommandResult full =
      testing::run_cli(render_args(scene, "1-4", out + "/f.####" + ext, extra + " --skip-existing"),
                       dir, "", "trap '' XFSZ; prlimit --fsize=" + std::to_string(limit));
  EXPECT_EQ(full.exit_code, 1) << full.err;
  EXPECT_NE(full.err.find(": cannot write '" + out + "/f.000"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("frame "), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("File too large"), std::string::npos) << full.err;
  EXPECT_TRUE(debris(out, early).empty()) << debris(out, early)[0];
  for (const std::string& name : early) {
    EXPECT_TRUE(slurp(out + "/" + name) == slurp(ref + "/" + name)) << name;
  }

  const CommandResult resumed = testing::run_cli(
      render_args(scene, "1-4", out + "/f.####" + ext, extra + " --skip-existing"), dir);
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
  const std::string scene = noise_scene(dir);
  const std::string ref = dir.file("ref"), out = dir.file("small");
  fs::create_directories(ref);
  fs::create_directories(out);
  ASSERT_EQ(testing::run_cli(render_args(scene, "1-12", ref + "/f.####.png"), dir).exit_code, 0);
  // Room for a few of the 12 frames (≈ 16 KB each).
  if (std::system(("mount -t tmpfs -o size=64k tmpfs " + out + " 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "mount -t tmpfs is not allowed here";
  }
  struct Unmount {
    std::string dir;
    ~Unmount() { [[maybe_unused]] int r = std::system(("umount " + dir).c_str()); }
  } unmount{out};
  const CommandResult full = testing::run_cli(render_args(scene, "1-12", out + "/f.####.png"), dir);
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
      testing::run_cli(render_args(scene, "1-12", out + "/f.####.png", "--skip-existing"), dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const std::string& name : frame_names(".png", 1, 12)) {
    EXPECT_TRUE(slurp(out + "/" + name) == slurp(ref + "/" + name)) << name;
  }
}

}  // namespace
}  // namespace morphox
