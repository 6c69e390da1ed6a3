// Hostile and unusual source images: each is either read correctly or refused with exit 2 and
// a message naming the scene's line, the file and what is wrong with it, before any pixel
// memory is allocated for a size the header merely claims.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "renderer/image/image_limits.h"
#include "tests/renderer/image/handmade_png.h"
#include "tests/test_support.h"
#include "tests/tools/cli_support.h"

namespace morphox {
namespace {

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;
using testing::CommandResult;
using testing::slurp;
using testing::TempDir;

const std::string kExample = std::string(MORPHOX_SOURCE_DIR) + "/examples/01_star_to_circle";

// A scene reading `image` (at least 44 × 44 px) under a small square cage that shrinks over two
// frames: quick to prepare whatever the image.
std::string scene_with_image(const TempDir& dir, const std::string& image) {
  const std::string path = dir.file("scene.yaml");
  std::ofstream(path) << "morphox: 1\nimage: " << image
                      << "\ncage: [[4, 4], [40, 4], [40, 40], [4, 40]]\n"
                         "timeline:\n  keys:\n    - {frame: 1, pose: rest}\n"
                         "    - frame: 2\n      pose: {from: rest, scale: {by: 0.5}}\n";
  return path;
}

CommandResult render(const TempDir& dir, const std::string& image) {
  return testing::run_cli("render " + scene_with_image(dir, image) +
                              " --frames 1 --progress none -q --overwrite -o " +
                              dir.file("f.#.png"),
                          dir);
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A PNG whose IHDR claims width × height RGBA pixels, followed by a few bytes of image data.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
  return testing::handmade_png(width, height, 8, 6, "", std::string(64, '\0'));
}

void expect_refused(const CommandResult& r, const std::string& file, const std::string& why) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("scene.yaml:2:8: error: cannot read image '" + file + "'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
}

// A plate written by OIIO with `channels` of `type`, origin (x, y).
std::string write_plate(const TempDir& dir, const std::string& name, int channels,
                        OIIO::TypeDesc type, int x = 0, int y = 0) {
  const std::string path = dir.file(name);
  OIIO::ImageSpec spec(64, 48, channels, type);
  spec.x = x;
  spec.y = y;
  std::vector<float> values(std::size_t(64 * 48 * channels));
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = float(i % 97) / 96.0f;
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  EXPECT_TRUE(out->close());
  return path;
}

TEST(ImageFaults, TruncatedFilesAreRefusedNamingTheFile) {
  TempDir dir;
  const std::string plate = slurp(kExample + "/star.png");
  write_bytes(dir.file("half.png"), plate.substr(0, plate.size() / 2));
  expect_refused(render(dir, dir.file("half.png")), dir.file("half.png"),
                 "not a readable PNG file");
  write_bytes(dir.file("head.png"), plate.substr(0, 12));
  expect_refused(render(dir, dir.file("head.png")), dir.file("head.png"), "");
  // An EXR cut inside its pixels.
  const std::string whole = slurp(write_plate(dir, "whole.exr", 4, OIIO::TypeDesc::HALF));
  const std::string exr = dir.file("cut.exr");
  write_bytes(exr, whole.substr(0, whole.size() / 3));
  expect_refused(render(dir, exr), exr, "not a readable OpenEXR file");
  EXPECT_FALSE(fs::exists(dir.file("f.1.png")));
}

TEST(ImageFaults, AHeaderClaimingAnEnormousSizeIsRefusedBeforeReading) {
  TempDir dir;
  for (std::uint32_t side : {30000u, 2000000000u}) {
    const std::string path = dir.file(std::to_string(side) + ".png");
    write_bytes(path, png_claiming(side, side));
    const CommandResult r = render(dir, path);
    expect_refused(r, path,
                   "its header claims " + std::to_string(side) + " x " + std::to_string(side) +
                       " pixels, more than morphox reads");
    // `check` knows it from the header too.
    const CommandResult check = testing::run_cli("check " + scene_with_image(dir, path), dir);
    EXPECT_EQ(check.exit_code, 2) << check.err;
    EXPECT_NE(check.err.find("more than morphox reads"), std::string::npos) << check.err;
  }
  EXPECT_EQ(source_size_error(16384, 16384), "");
  EXPECT_NE(source_size_error(16385, 16384), "");
  EXPECT_NE(source_size_error(kMaxSourceSide + 1, 1), "");
}

TEST(ImageFaults, AWrongExtensionIsReadByContent) {
  TempDir dir;
  fs::copy_file(write_plate(dir, "plate.png", 3, OIIO::TypeDesc::UINT8), dir.file("plate.exr"));
  EXPECT_EQ(render(dir, dir.file("plate.exr")).exit_code, 0);
  write_bytes(dir.file("text.png"), "this is not an image at all, whatever its name says");
  const CommandResult r = render(dir, dir.file("text.png"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(dir.file("text.png")), std::string::npos) << r.err;
}

TEST(ImageFaults, GreyGreyAlphaSixteenBitAndOffsetDataWindowsRender) {
  TempDir dir;
  const std::vector<std::string> plates = {
      write_plate(dir, "grey.png", 1, OIIO::TypeDesc::UINT8),
      write_plate(dir, "grey_alpha.png", 2, OIIO::TypeDesc::UINT8),
      write_plate(dir, "rgba16.png", 4, OIIO::TypeDesc::UINT16),
      // The data window is the image (as OIIO reads it); its offset from the display window
      // does not matter.
      write_plate(dir, "far.exr", 4, OIIO::TypeDesc::HALF, 1000000, -500000),
  };
  for (const std::string& plate : plates) {
    const CommandResult r = render(dir, plate);
    EXPECT_EQ(r.exit_code, 0) << plate << ": " << r.err;
    EXPECT_TRUE(fs::exists(dir.file("f.1.png"))) << plate;
    fs::remove(dir.file("f.1.png"));
  }
}

}  // namespace
}  // namespace morphox
