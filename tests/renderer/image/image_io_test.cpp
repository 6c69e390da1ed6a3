// Colour on the way in and out: the source's colour space (its tag or image_colorspace:),
// linearisation before premultiplication, and PNG output un-premultiplied before the sRGB
// transfer function. Files are written and read back with OpenImageIO directly, independently
// of the code under test.

#include "renderer/image/image_io.h"

#include <gtest/gtest.h>

#include <OpenImageIO/color.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// A 1×1 8-bit RGBA PNG holding `rgba` as stored (straight alpha), tagged `tag` ("" = no tag).
void write_png_pixel(const std::string& path, std::array<unsigned char, 4> rgba,
                     const std::string& tag) {
  OIIO::ImageSpec spec(1, 1, 4, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!tag.empty()) spec.attribute("oiio:ColorSpace", tag);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgba.data()));
  ASSERT_TRUE(out->close());
}

// The first pixel of an RGBA file as stored (alpha left unassociated), as `T`.
template <typename T>
std::array<T, 4> read_first_pixel(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  std::array<T, 4> rgba{};
  if (!in) {
    ADD_FAILURE() << OIIO::geterror();
    return rgba;
  }
  std::vector<T> all(std::size_t(in->spec().width) * in->spec().height * 4);
  EXPECT_TRUE(in->read_image(0, 0, 0, 4, OIIO::BaseTypeFromC<T>::value, all.data()));
  std::copy_n(all.begin(), 4, rgba.begin());
  return rgba;
}

float rec709_to_linear(float v) {
  return v < 0.081f ? v / 4.5f : std::pow((v + 0.099f) / 1.099f, 1.0f / 0.45f);
}

constexpr float k128 = 128.0f / 255.0f;

TEST(SourceColour, DeclaredSpaceDecidesTheLinearValue) {
  TempDir dir;
  const std::string path = dir.file("grey.png");
  write_png_pixel(path, {128, 128, 128, 255}, "");
  struct Case {
    const char* space;
    float expected;
  };
  for (const Case& c :
       {Case{"Linear", k128}, Case{"linear", k128}, Case{"sRGB", OIIO::sRGB_to_linear(k128)},
        Case{"Rec709", rec709_to_linear(k128)}, Case{"Gamma2.2", std::pow(k128, 2.2f)}}) {
    const Image image = read_source_image(path, c.space);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(image.pixels()[ch], c.expected, 2e-4) << c.space;
    EXPECT_EQ(image.pixels()[3], 1.0f) << c.space;
  }
  // The sRGB and linear readings differ a lot: the declared space is really used.
  EXPECT_GT(k128 - OIIO::sRGB_to_linear(k128), 0.25f);
}

TEST(SourceColour, FileTagIsUsedWithoutADeclaration) {
  TempDir dir;
  write_png_pixel(dir.file("untagged.png"), {128, 128, 128, 255}, "");
  write_png_pixel(dir.file("linear.png"), {128, 128, 128, 255}, "Linear");
  write_png_pixel(dir.file("gamma.png"), {128, 128, 128, 255}, "Gamma2.2");
  EXPECT_NEAR(read_source_image(dir.file("untagged.png")).pixels()[0], OIIO::sRGB_to_linear(k128),
              2e-4);
  EXPECT_NEAR(read_source_image(dir.file("linear.png")).pixels()[0], k128, 2e-4);
  EXPECT_NEAR(read_source_image(dir.file("gamma.png")).pixels()[0], std::pow(k128, 2.2f), 2e-4);
  // A declaration overrides the tag.
  EXPECT_NEAR(read_source_image(dir.file("linear.png"), "sRGB").pixels()[0],
              OIIO::sRGB_to_linear(k128), 2e-4);
}

TEST(SourceColour, LinearisesStraightColourThenPremultiplies) {
  TempDir dir;
  const std::string path = dir.file("half_alpha.png");
  write_png_pixel(path, {188, 188, 188, 128}, "sRGB");
  const Image image = read_source_image(path);
  const float alpha = k128;
  EXPECT_NEAR(image.pixels()[3], alpha, 1e-6);
  // sRGB 188 is linear ≈ 0.5029 before premultiplication; linearising the premultiplied value
  // instead would give ≈ 0.115 here.
  EXPECT_NEAR(image.pixels()[0], OIIO::sRGB_to_linear(188.0f / 255.0f) * alpha, 2e-4);
}

TEST(SourceColour, UnknownNamesAreRefusedWithTheValidOnes) {
  EXPECT_EQ(colour_space_error("sRGB"), "");
  EXPECT_EQ(colour_space_error("Linear"), "");
  EXPECT_EQ(colour_space_error("Rec709"), "");
  EXPECT_EQ(colour_space_error("Gamma2.2"), "");
  const std::string problem = colour_space_error("no-such-space");
  EXPECT_NE(problem.find("unknown colour space 'no-such-space'"), std::string::npos) << problem;
  EXPECT_NE(problem.find("sRGB"), std::string::npos) << problem;
  EXPECT_NE(problem.find("GammaX.Y"), std::string::npos) << problem;
  EXPECT_NE(colour_space_error(""), "");
}

TEST(FrameColour, PngUnpremultipliesBeforeTheTransferFunction) {
  TempDir dir;
  const std::string path = dir.file("frame.png");
  Image frame(2, 1);
  // Linear 0.5 at 50 % alpha (premultiplied 0.25), and a transparent pixel.
  float* p = frame.at(0, 0);
  p[0] = p[1] = p[2] = 0.25f;
  p[3] = 0.5f;
  ASSERT_TRUE(write_frame(path, frame, FrameWriteSettings{}));
  const std::array<unsigned char, 4> stored = read_first_pixel<unsigned char>(path);
  // sRGB(0.5) = 188; un-premultiplying after the transfer function (or not at all) would give
  // 137, the dark fringe.
  for (int c = 0; c < 3; ++c) EXPECT_EQ(int(stored[c]), 188);
  EXPECT_EQ(int(stored[3]), 128);
  // Round trip through the reader: back to linear premultiplied within 8-bit quantisation.
  const Image back = read_source_image(path);
  EXPECT_NEAR(back.pixels()[0], 0.25f, 3e-3);
  EXPECT_NEAR(back.pixels()[3], 0.5f, 3e-3);
  EXPECT_EQ(back.pixels()[7], 0.0f);
}

// Writes the one-pixel frame `rgba` (linear, premultiplied) at `depth` to `path`.
void write_one_pixel(const std::string& path, const std::array<float, 4>& rgba, OutputDepth depth) {
  Image frame(1, 1);
  std::copy(rgba.begin(), rgba.end(), frame.pixels().begin());
  FrameWriteSettings settings;
  settings.depth = depth;
  ASSERT_TRUE(write_frame(path, frame, settings));
}

TEST(FrameColour, SixteenBitPngUnpremultipliesToo) {
  TempDir dir;
  const std::string path = dir.file("frame16.png");
  write_one_pixel(path, {0.25f, 0.25f, 0.25f, 0.5f}, OutputDepth::uint16);
  const std::array<float, 4> stored = read_first_pixel<float>(path);
  EXPECT_NEAR(stored[0], OIIO::linear_to_sRGB(0.5f), 1e-4);
  EXPECT_NEAR(stored[3], 0.5f, 1e-4);
}

TEST(FrameColour, ExrStaysLinearAndPremultiplied) {
  TempDir dir;
  const std::string path = dir.file("frame.exr");
  const std::array<float, 4> rgba = {0.25f, 0.125f, 0.0625f, 0.5f};
  write_one_pixel(path, rgba, OutputDepth::float32);
  const std::array<float, 4> stored = read_first_pixel<float>(path);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(stored[c], rgba[c]);
}

}  // namespace
}  // namespace morphox
