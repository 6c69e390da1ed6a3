// End-to-end: outputs that are not regular files (core/output_target.h) through the commands
// that write them: `-o -`, devices, FIFOs, links, and the paths refused.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "renderer/image/image_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/special_files.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

namespace fs = std::filesystem;

const std::string kRefusal =
    " (outputs are regular files, character devices such as /dev/null, or FIFOs)";

std::string traced_image(const TempDir& dir) {
  write_frame(dir.file("shape.png"), alpha_image(72, 64, blob(36, 32, 18)), {});
  return dir.file("shape.png");
}

void expect_no_temp_files(const TempDir& dir) {
  EXPECT_EQ(temp_files_under(dir.path()), std::vector<std::string>{});
}

// The cage file `cage IMAGE -o FILE` writes, for comparing with what other outputs receive.
std::string cage_file(const TempDir& dir, const std::string& image) {
  const CommandResult r = run_cli("cage " + image + " --vertices 12 -o " + dir.file("c.txt"), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(dir.file("c.txt"));
  fs::remove(dir.file("c.txt"));
  EXPECT_FALSE(text.empty());
  return text;
}

TEST(CliOutputs, DashWritesTheCageAndTheStarterSceneToStandardOutput) {
  TempDir dir;
  const std::string image = traced_image(dir);
  const std::string expected = cage_file(dir, image);
  // Run in `dir`, where a file named "-" would appear.
  const std::string in_dir = "cd " + dir.path().string() + " &&";
  const CommandResult cage = run_cli("cage " + image + " --vertices 12 -o -", dir, "", in_dir);
  ASSERT_EQ(cage.exit_code, 0) << cage.err;
  EXPECT_EQ(cage.out, expected);
  EXPECT_FALSE(fs::exists(dir.file("-")));

  const CommandResult init = run_cli("init " + image + " -o -", dir, "", in_dir);
  ASSERT_EQ(init.exit_code, 0) << init.err;
  EXPECT_NE(init.out.find("\nimage: "), std::string::npos) << init.out;
  EXPECT_NE(init.out.find("\ncage: "), std::string::npos) << init.out;
  EXPECT_NE(init.err.find("morphox: wrote the scene ("), std::string::npos) << init.err;
  EXPECT_FALSE(fs::exists(dir.file("-")));
  expect_no_temp_files(dir);
}

TEST(CliOutputs, ACageIntoACharacterDeviceLeavesItADevice) {
  TempDir dir;
  const std::string image = traced_image(dir);
  const std::string node = dir.file("null");
  if (const int e = make_null_device(node); e != 0) {
    GTEST_SKIP() << "mknod needs root: " << std::strerror(e);
  }
  const std::string png_node = dir.file("null.png");  // the preview's format is its extension
  ASSERT_EQ(make_null_device(png_node), 0);
  const CommandResult r =
      run_cli("cage " + image + " --vertices 12 -o " + node + " --preview " + png_node, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(file_type(node), S_IFCHR);
  EXPECT_EQ(file_type(png_node), S_IFCHR);
  const CommandResult init = run_cli("init " + image + " --force -o " + node, dir);
  ASSERT_EQ(init.exit_code, 0) << init.err;
  EXPECT_EQ(file_type(node), S_IFCHR);
  expect_no_temp_files(dir);
}

TEST(CliOutputs, ACageIntoAFifoArrivesWhole) {
  TempDir dir;
  const std::string image = traced_image(dir);
  const std::string expected = cage_file(dir, image);
  FifoReader reader(dir.file("pipe"));
  ASSERT_TRUE(reader.ok());
  const CommandResult r = run_cli("cage " + image + " --vertices 12 -o " + dir.file("pipe"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(reader.bytes(), expected);
  EXPECT_EQ(file_type(dir.file("pipe")), S_IFIFO);
  expect_no_temp_files(dir);
}

// `cage -o` fails as for any unwritable output (exit 1), naming the path and what it is.
TEST(CliOutputs, DirectoriesSocketsAndBlockDevicesAreRefusedByName) {
  TempDir dir;
  const std::string image = traced_image(dir);
  fs::create_directories(dir.file("folder"));
  const BoundSocket socket(dir.file("s.sock"));
  ASSERT_TRUE(socket.ok());
  std::vector<std::pair<std::string, std::string>> refused = {
      {dir.file("folder"), "it is a directory"}, {dir.file("s.sock"), "it is a socket"}};
  if (make_device(dir.file("disk"), S_IFBLK, 7, 200) == 0) {
    refused.push_back({dir.file("disk"), "it is a block device"});
  } else {
    std::cerr << "(block device case skipped: mknod needs root)\n";
  }
  for (const auto& [path, what] : refused) {
    const CommandResult r = run_cli("cage " + image + " --vertices 12 -o " + path, dir);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "morphox: error: cannot write '" + path + "': " + what + kRefusal + "\n");
  }
  EXPECT_TRUE(fs::is_directory(dir.file("folder")));
  EXPECT_EQ(file_type(dir.file("s.sock")), S_IFSOCK);
  expect_no_temp_files(dir);
}

std::string three_frame_scene(const TempDir& dir) {
  write_frame(dir.file("src.png"), pattern_image(48, 32), {});
  std::ofstream(dir.file("scene.yaml")) << "morphox: 1\n"
                                           "image: src.png\n"
                                           "cage: [[4, 4], [44, 4], [24, 28]]\n"
                                           "timeline:\n"
                                           "  frames: 1-3\n"
                                           "  keys:\n"
                                           "    - {frame: 1, pose: rest}\n"
                                           "    - {frame: 3, pose: {rotate: {degrees: 20}}}\n"
                                           "output: {path: out/f.####.png}\n";
  return dir.file("scene.yaml");
}

// Each frame path by the same rules: frame 2 a link (kept, its target written), frame 3 a
// FIFO (the PNG arrives in it); then a socket at frame 2 fails that frame by name.
TEST(CliOutputs, RenderWritesEachFramePathByTheSameRules) {
  TempDir dir;
  const std::string scene = three_frame_scene(dir);
  fs::create_directories(dir.file("out"));
  fs::create_directories(dir.file("kept"));
  std::ofstream(dir.file("kept/two.png")) << "an older frame";
  fs::create_symlink("../kept/two.png", dir.file("out/f.0002.png"));
  {
    FifoReader reader(dir.file("out/f.0003.png"));
    ASSERT_TRUE(reader.ok());
    const CommandResult r = run_cli("render " + scene + " -q --overwrite --threads 1", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(reader.bytes().substr(0, 8), "\x89PNG\r\n\x1a\n");
  }
  EXPECT_EQ(file_type(dir.file("out/f.0001.png")), S_IFREG);
  EXPECT_EQ(file_type(dir.file("out/f.0002.png")), S_IFLNK);
  EXPECT_EQ(file_type(dir.file("out/f.0003.png")), S_IFIFO);
  EXPECT_EQ(staged_temp_files("f.0003"), std::vector<std::string>{});
  EXPECT_EQ(read_image_size(dir.file("kept/two.png")).width, 48);
  expect_no_temp_files(dir);

  fs::remove(dir.file("out/f.0002.png"));
  const BoundSocket socket(dir.file("out/f.0002.png"));
  ASSERT_TRUE(socket.ok());
  fs::remove(dir.file("out/f.0003.png"));
  const CommandResult r = run_cli("render " + scene + " -q --overwrite --threads 1", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "morphox: error: rendering '" + scene + "': frame 2 ('" +
                       dir.file("out/f.0002.png") + "'): cannot write '" +
                       dir.file("out/f.0002.png") + "': it is a socket" + kRefusal + "\n");
  EXPECT_EQ(file_type(dir.file("out/f.0002.png")), S_IFSOCK);
  expect_no_temp_files(dir);
}

// ffprobe's "width,height,frames" of a video file.
std::string probe_video(const TempDir& dir, const std::string& path) {
  const std::string probe = dir.file("probe.txt");
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames -of csv=p=0 " +
      path + " > " + probe + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << slurp(probe);
  const std::string result = slurp(probe);
  fs::remove(probe);
  return result;
}

// A video (ffmpeg's MP4 seeks back to its index) reaches a FIFO whole, a link's target is
// replaced, a folder refused; GIFs and contact sheets as frames (FrameOutputs tests).
TEST(CliOutputs, PreviewVideosReachFifosAndLinkTargets) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ffmpeg is not installed (tools/setup.sh installs it)";
  }
  TempDir dir;
  const std::string scene = three_frame_scene(dir);
  {
    FifoReader reader(dir.file("pipe.mp4"));
    ASSERT_TRUE(reader.ok());
    const CommandResult r = run_cli("preview " + scene + " -o " + dir.file("pipe.mp4"), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ofstream(dir.file("received.mp4"), std::ios::binary) << reader.bytes();
  }
  EXPECT_EQ(file_type(dir.file("pipe.mp4")), S_IFIFO);
  EXPECT_EQ(probe_video(dir, dir.file("received.mp4")), "48,32,3\n");

  fs::create_directories(dir.file("v"));
  std::ofstream(dir.file("v/a.mp4")) << "an older video";
  fs::create_symlink("v/a.mp4", dir.file("latest.mp4"));
  const CommandResult r = run_cli("preview " + scene + " -o " + dir.file("latest.mp4"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(file_type(dir.file("latest.mp4")), S_IFLNK);
  EXPECT_EQ(probe_video(dir, dir.file("v/a.mp4")), "48,32,3\n");

  fs::create_directories(dir.file("folder.mp4"));
  const CommandResult refused = run_cli("preview " + scene + " -o " + dir.file("folder.mp4"), dir);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("cannot write '" + dir.file("folder.mp4") + "': it is a directory" +
                             kRefusal),
            std::string::npos)
      << refused.err;
  expect_no_temp_files(dir);
  EXPECT_EQ(staged_temp_files("pipe"), std::vector<std::string>{});
}

}  // namespace
}  // namespace morphox::testing
