// End-to-end: `morphox cage`, `cage: {trace: …}` in check and poses, `morphox init`.

#include <gtest/gtest.h>

#include <filesystem>

#include "renderer/image/image_io.h"
#include "tests/renderer/trace/trace_support.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

void write_blob(const TempDir& dir, const std::string& name = "shape.png") {
  write_frame(dir.file(name), alpha_image(72, 64, blob(36, 32, 18)), {});
}

TEST(CliCage, WritesAPointListThatCoordsReads) {
  TempDir dir;
  write_blob(dir);
  const CommandResult r =
      run_cli("cage " + dir.file("shape.png") + " --vertices 12 -o " + dir.file("cage.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("traced 12 vertices"), std::string::npos) << r.err;
  const std::vector<std::string> lines = lines_of(slurp(dir.file("cage.txt")));
  ASSERT_EQ(lines.size(), 13u);
  EXPECT_EQ(lines[0].substr(0, 17), "# cage traced fro");
  EXPECT_NE(lines[0].find("shortest edge"), std::string::npos);
  const CommandResult coords =
      run_cli("coords --method mean-value --cage " + dir.file("cage.txt"), dir, "36 32\n");
  ASSERT_EQ(coords.exit_code, 0) << coords.err;
  EXPECT_EQ(lines_of(coords.out).size(), 1u);
}

TEST(CliCage, YamlLineAndPreview) {
  TempDir dir;
  write_blob(dir);
  const CommandResult r = run_cli(
      "cage " + dir.file("shape.png") + " --yaml --margin 2 --preview " + dir.file("p.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 8), "cage: [[");
  EXPECT_EQ(lines_of(r.out).size(), 1u);
  const ImageSize size = read_image_size(dir.file("p.png"));
  EXPECT_EQ(size.width, 72 * 10);  // enlarged ×⌊768 / 72⌋ so the labels read
  EXPECT_EQ(size.height, 64 * 10);
}

TEST(CliCage, TransparentImageAndBadOptionsExitTwo) {
  TempDir dir;
  write_frame(dir.file("clear.png"), Image(16, 16), {});
  CommandResult r = run_cli("cage " + dir.file("clear.png"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fully transparent"), std::string::npos) << r.err;
  write_blob(dir);
  r = run_cli("cage " + dir.file("shape.png") + " --margin -3", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("margin:"), std::string::npos) << r.err;
  r = run_cli("cage " + dir.file("shape.png") + " --vertices 8 --tolerance 2", dir);
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("cage " + dir.file("missing.png"), dir);
  EXPECT_EQ(r.exit_code, 2);
}

const char* kTracedScene =
    "morphox: 1\nimage: shape.png\ncage: {trace: {vertices: 10, margin: 3}}\n"
    "coordinates: {exterior: clear}\n"
    "timeline: {keys: [{frame: 1, pose: rest}, {frame: 4, pose: {rotate: {degrees: 20}}}]}\n"
    "output: {path: out/f.#.png}\n";

TEST(CliCage, CheckAndPosesPrintTheTracedCage) {
  TempDir dir;
  write_blob(dir);
  std::ofstream(dir.file("scene.yaml")) << kTracedScene;
  const CommandResult check = run_cli("check " + dir.file("scene.yaml"), dir);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("cage:        10 vertices, traced: [["), std::string::npos) << check.out;
  const CommandResult json = run_cli("check --json " + dir.file("scene.yaml"), dir);
  EXPECT_NE(json.out.find("\"vertices\": 10"), std::string::npos) << json.out;
  const CommandResult poses = run_cli("poses " + dir.file("scene.yaml"), dir);
  ASSERT_EQ(poses.exit_code, 0) << poses.err;
  const std::vector<std::string> lines = lines_of(poses.out);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].substr(0, 20), "# traced rest cage: ");
  // The scene's cage is the one `morphox cage` prints for the same options.
  const CommandResult cage =
      run_cli("cage " + dir.file("shape.png") + " --vertices 10 --margin 3 --yaml", dir);
  EXPECT_EQ("# traced rest cage: " + cage.out.substr(6), lines[0] + "\n");
}

TEST(CliCage, ATracedSceneOfATransparentImageIsASceneError) {
  TempDir dir;
  write_frame(dir.file("shape.png"), Image(16, 16), {});
  std::ofstream(dir.file("scene.yaml")) << kTracedScene;
  const CommandResult r = run_cli("check " + dir.file("scene.yaml"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scene.yaml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": error: cage.trace: cannot trace"), std::string::npos) << r.err;
}

TEST(CliInit, WritesAStarterSceneThatRendersAsWritten) {
  TempDir dir;
  write_blob(dir, "art.png");
  std::filesystem::create_directories(dir.path() / "anim");
  const std::string scene = dir.file("anim/scene.yaml");
  CommandResult r = run_cli("init " + dir.file("art.png") + " -o " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(scene);
  EXPECT_NE(text.find("image: ../art.png"), std::string::npos) << text;
  EXPECT_NE(text.find("cage: {trace: {margin: 4, vertices: 16}}"), std::string::npos);
  EXPECT_NE(text.find("\n# "), std::string::npos);  // commented
  r = run_cli("init " + dir.file("art.png") + " -o " + scene, dir);
  EXPECT_EQ(r.exit_code, 2);  // refuses to replace it without --force

  r = run_cli("check " + scene, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("48 frame(s) 1..48 at 24 fps"), std::string::npos) << r.out;
  r = run_cli("render " + scene + " --frames 1,10,36 -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"0001", "0010", "0036"}) {
    EXPECT_TRUE(
        std::filesystem::exists(dir.path() / "anim/out" / ("art." + std::string(f) + ".png")));
  }
  // Frame 1 is the rest pose: the image itself.
  const Image rest = read_source_image(dir.file("anim/out/art.0001.png"));
  const Image source = read_source_image(dir.file("art.png"));
  EXPECT_LE(max_abs_difference(rest, source), 1e-6);
}

}  // namespace
}  // namespace morphox::testing
