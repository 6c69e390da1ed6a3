// End-to-end: `render --memory-limit`, the mesh line of `render -v` and the memory estimate of
// `check --json`.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

using testing::CommandResult;
using testing::TempDir;

const std::string kStar =
    std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle/scene.yaml";

TEST(CliMemory, AScenePastTheLimitIsRefusedWithExitTwoOnTheField) {
  TempDir dir;
  const CommandResult r = testing::run_cli(
      "render " + kStar + " --memory-limit 1M -o " + dir.file("s.####.png") + " --frames 1", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // No canvas.size in the file: the source's size sets the canvas, so `image:` is blamed.
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("scene\\.yaml:[0-9]+:[0-9]+: error: image: the render would need about "
                        "[0-9.]+ MB .*more than the memory limit of 1 MB \\(--memory-limit\\)")))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("s.0001.png")));

  const CommandResult canvas =
      testing::run_cli("render " + kStar + " --set 'canvas.size=[300000, 200000]' -o " +
                           dir.file("c.####.png") + " --frames 1",
                       dir);
  EXPECT_EQ(canvas.exit_code, 2) << canvas.err;
  EXPECT_NE(canvas.err.find("error: canvas.size: the render would need about"), std::string::npos)
      << canvas.err;
}

TEST(CliMemory, VerbosePrintsTheMeshAndTable) {
  TempDir dir;
  const CommandResult r = testing::run_cli(
      "render " + kStar + " -v --memory-limit 4G --frames 1 -o " + dir.file("s.####.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("morphox: mesh [0-9]+ vertices, [0-9]+ triangles; pose-basis table "
                        "\\(1 direction\\) [0-9]+ bytes; memory estimate [0-9.]+ MB of 4.00 GB "
                        "allowed")))
      << r.err;
  // The star morphs to one pose: one direction besides the affine part. ARAP in-betweens are
  // no combinations of the keys, so there the table is the coordinates themselves.
  const CommandResult arap =
      testing::run_cli("render " + kStar + " -v --set timeline.interpolation=arap --frames 1 -o " +
                           dir.file("a.####.png"),
                       dir);
  ASSERT_EQ(arap.exit_code, 0) << arap.err;
  EXPECT_TRUE(std::regex_search(arap.err, std::regex("triangles; coordinate table [0-9]+ bytes")))
      << arap.err;
}

TEST(CliMemory, CheckJsonHasTheEstimate) {
  TempDir dir;
  const CommandResult r = testing::run_cli("check --json " + kStar, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex("\"memory\": \\{\"estimated\": true, \"mesh_vertices\": [1-9][0-9]*, "
                        "\"mesh_triangles\": [1-9][0-9]*, \"table_bytes\": [1-9][0-9]*, "
                        "\"table_form\": \"pose-basis\", \"basis_directions\": 1, "
                        "\"total_bytes\": [1-9][0-9]*, \"limit_bytes\": [1-9][0-9]*\\}")))
      << r.out;
  EXPECT_NE(r.out.find("\"map_tolerance\": 0.07"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace morphox
