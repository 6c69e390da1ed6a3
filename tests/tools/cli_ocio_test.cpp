// `image_colorspace:` with an OpenColorIO config named by $OCIO, end to end: a colour space that
// exists only in that config is accepted and applied, and refused without it.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "renderer/image/image_io.h"
#include "tests/tools/cli_support.h"

namespace morphox::testing {
namespace {

const std::string kExample = std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle";

// A config whose only non-linear space decodes by squaring (to_scene_reference: x^2).
constexpr const char* kConfig = R"(ocio_profile_version: 2
roles:
  default: lin
  scene_linear: lin
  data: raw
displays:
  screen:
    - !<View> {name: raw, colorspace: raw}
colorspaces:
  - !<ColorSpace>
    name: lin
    family: linear
    encoding: scene-linear
  - !<ColorSpace>
    name: raw
    isdata: true
  - !<ColorSpace>
    name: square_gamma
    to_scene_reference: !<ExponentTransform> {value: [2, 2, 2, 1]}
)";

// Example 01 at its rest frame, over a constant grey source of the star image's size, decoded
// from `colour_space`; returns the scene path.
std::string grey_scene(const TempDir& dir, const std::string& colour_space) {
  const ImageSize size = read_image_size(kExample + "/star.png");
  Image grey(size.width, size.height);
  for (std::size_t i = 0; i < grey.pixels().size(); i += 4) {
    grey.pixels()[i] = grey.pixels()[i + 1] = grey.pixels()[i + 2] = 0.2f;
    grey.pixels()[i + 3] = 1.0f;
  }
  write_frame(dir.file("grey.png"), grey, FrameWriteSettings{});
  std::string text = slurp(kExample + "/scene.yaml");
  text = std::regex_replace(
      text, std::regex("image: star.png\n"),
      "image: " + dir.file("grey.png") + "\nimage_colorspace: " + colour_space + "\n");
  std::ofstream(dir.file("scene.yaml")) << text;
  std::ofstream(dir.file("config.ocio")) << kConfig;
  return dir.file("scene.yaml");
}

TEST(CliOcio, ConfigColourSpaceIsAppliedToTheSource) {
  TempDir dir;
  const std::string scene = grey_scene(dir, "square_gamma");
  const CommandResult r = run_cli("render " + scene + " --frames 1 --output " + dir.file("f.#.exr"),
                                  dir, "", "OCIO=" + dir.file("config.ocio"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The stored 8-bit value, decoded by squaring, is what the interior of the star shows.
  const Image stored = read_source_image(dir.file("grey.png"), "raw");
  const float code = stored.at(0, 0)[0];
  ASSERT_GT(code, 0.4f);  // 0.2 linear written as sRGB ≈ 0.48
  const Image frame = read_source_image(dir.file("f.1.exr"), "");
  const float* centre = frame.at(256, 250);
  EXPECT_NEAR(centre[3], 1.0f, 1e-3f);
  EXPECT_NEAR(centre[0], code * code, 2e-3f);  // half-float output
  EXPECT_NEAR(centre[2], code * code, 2e-3f);
}

TEST(CliOcio, ConfigColourSpaceIsUnknownWithoutTheConfig) {
  TempDir dir;
  const std::string scene = grey_scene(dir, "square_gamma");
  const CommandResult r = run_cli("render " + scene + " --frames 1 --output " + dir.file("f.#.exr"),
                                  dir, "", "env -u OCIO");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown colour space 'square_gamma'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("set $OCIO"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.1.exr")));
}

}  // namespace
}  // namespace morphox::testing
