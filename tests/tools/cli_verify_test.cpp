// `morphox verify`: the st pass checked against the exact coordinates, end to end.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

const std::string kExample = std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle";

// Example 01 with its coordinates section replaced by `coordinates` (YAML lines), written into
// `dir` with the image referenced by absolute path.
std::string example_with(const TempDir& dir, const std::string& coordinates) {
  std::string text = slurp(kExample + "/scene.yaml");
  text =
      std::regex_replace(text, std::regex("image: star.png"), "image: " + kExample + "/star.png");
  text = std::regex_replace(
      text, std::regex("coordinates:\n  method: mean-value\n  exterior: clear\n"), coordinates);
  const std::string path = dir.file("scene.yaml");
  std::ofstream(path) << text;
  return path;
}

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(json, m, std::regex("\"" + key + "\": ([0-9.eE+-]+)"))) << json;
  return m.empty() ? -1.0 : std::stod(m[1]);
}

TEST(CliVerify, ExampleIsWithinATenthOfAPixel) {
  TempDir dir;
  const CommandResult r = run_cli("verify " + kExample + "/scene.yaml --frame 24 --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_LT(json_number(r.out, "max_px"), 0.1);
  EXPECT_GT(json_number(r.out, "pixels"), 10000);
  EXPECT_NE(r.out.find("\"pass\": true"), std::string::npos) << r.out;
}

TEST(CliVerify, CoarseMeshReportsALargerError) {
  TempDir dir;
  const std::string fine = run_cli("verify " + kExample + "/scene.yaml --frame 24 --json", dir).out;
  const std::string scene = example_with(dir,
                                         "coordinates:\n  method: mean-value\n  exterior: clear\n"
                                         "  mesh: {spacing: 400, tolerance: 10, map_tolerance: 100}\n");
  const CommandResult coarse = run_cli("verify " + scene + " --frame 24 --json", dir);
  EXPECT_EQ(coarse.exit_code, 1) << coarse.out << coarse.err;
  EXPECT_GT(json_number(coarse.out, "max_px"), 10 * json_number(fine, "max_px"));
  EXPECT_GT(json_number(coarse.out, "max_px"), 0.1);
  EXPECT_NE(coarse.out.find("\"pass\": false"), std::string::npos) << coarse.out;
  // A tolerance loose enough accepts it.
  const CommandResult loose = run_cli("verify " + scene + " --frame 24 --tolerance 1000", dir);
  EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  EXPECT_NE(loose.out.find("ok"), std::string::npos) << loose.out;
}

TEST(CliVerify, BadInputExitsTwo) {
  TempDir dir;
  EXPECT_EQ(run_cli("verify " + kExample + "/scene.yaml", dir).exit_code, 2);  // no --frame
  const std::string inverse =
      example_with(dir, "coordinates:\n  method: mean-value\n  mapping: inverse\n");
  const CommandResult r = run_cli("verify " + inverse + " --frame 2", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mapping: forward"), std::string::npos) << r.err;
}

TEST(CliVerify, SetOverridesTheScene) {
  TempDir dir;
  // The same coarse mesh as above, given on the command line instead of in the file.
  const CommandResult r = run_cli(
      "verify " + kExample + "/scene.yaml --frame 24 --json --set coordinates.mesh.spacing=400" +
          " --set coordinates.mesh.tolerance=10 --set coordinates.mesh.map_tolerance=100",
      dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_GT(json_number(r.out, "max_px"), 0.1);
  EXPECT_EQ(run_cli("verify " + kExample + "/scene.yaml --frame 24 --set nonsense", dir).exit_code,
            2);
}

// Example 01 with `image_colorspace: NAME`, written into `dir`; returns the scene path.
std::string example_in_colour_space(const TempDir& dir, const std::string& name) {
  std::string text = slurp(kExample + "/scene.yaml");
  text = std::regex_replace(text, std::regex("image: star.png\n"),
                            "image: " + kExample + "/star.png\nimage_colorspace: " + name + "\n");
  const std::string path = dir.file("scene.yaml");
  std::ofstream(path) << text;
  return path;
}

TEST(CliCheckColour, UnknownImageColourSpaceIsReportedByCheck) {
  TempDir dir;
  const CommandResult r = run_cli("check " + example_in_colour_space(dir, "Lineer"), dir);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(":6:19: error: image_colorspace: unknown colour space 'Lineer'"),
            std::string::npos)
      << r.err;
  // A known name passes.
  EXPECT_EQ(run_cli("check " + example_in_colour_space(dir, "sRGB"), dir).exit_code, 0);
}

TEST(CliRenderColour, UnknownImageColourSpaceIsASceneError) {
  TempDir dir;
  const CommandResult r = run_cli("render " + example_in_colour_space(dir, "Lineer") +
                                      " --frames 1 --output " + dir.file("f.#.png"),
                                  dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(dir.file("scene.yaml") + ":6:19: error: image_colorspace: unknown colour "
                                                "space 'Lineer'"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.1.png")));
}

}  // namespace
}  // namespace morphox::testing
