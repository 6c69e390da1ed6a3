// GIF frame delays: error diffusion keeps the scene's rate over the sequence (within 1/200 s
// at every frame), and the delays reach the written file. Files are read back with
// OpenImageIO's GIF reader, independently of the block walker under test.

#include "renderer/image/gif_timing.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <vector>

#include "renderer/image/image_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

TEST(GifTiming, TwentyFourFpsAlternatesFourAndFiveHundredths) {
  const std::vector<int> delays = gif_frame_delays(24, {24, 1});
  const std::vector<int> first(delays.begin(), delays.begin() + 6);
  EXPECT_EQ(first, (std::vector<int>{4, 4, 5, 4, 4, 4}));
  EXPECT_EQ(std::accumulate(delays.begin(), delays.end(), 0), 100);  // 24 frames: 1 s exactly
}

TEST(GifTiming, EveryPrefixLastsItsFramesTimeWithinHalfAHundredth) {
  const std::vector<Rational> rates = {{1, 1},        {7, 1},        {12, 1}, {24, 1},
                                       {25, 1},       {30, 1},       {50, 1}, {25, 2},
                                       {24000, 1001}, {30000, 1001}, {48, 1}, {3, 7}};
  for (const Rational fps : rates) {
    const double per_frame = 100.0 * fps.denominator / fps.numerator;  // exact, in 1/100 s
    const std::vector<int> delays = gif_frame_delays(500, fps);
    ASSERT_EQ(delays.size(), 500u);
    long shown = 0;
    for (std::size_t k = 0; k < delays.size(); ++k) {
      EXPECT_GE(delays[k], int(std::floor(per_frame))) << fps.numerator << "/" << fps.denominator;
      EXPECT_LE(delays[k], int(std::ceil(per_frame))) << fps.numerator << "/" << fps.denominator;
      shown += delays[k];
      EXPECT_LE(std::abs(double(shown) - per_frame * double(k + 1)), 0.5 + 1e-9)
          << fps.numerator << "/" << fps.denominator << " after " << k + 1 << " frames";
    }
  }
}

TEST(GifTiming, AboveFiftyFpsEveryDelayIsTheViewersMinimum) {
  for (const Rational fps : {Rational{60, 1}, Rational{120, 1}, Rational{60000, 1001}}) {
    for (const int d : gif_frame_delays(100, fps)) EXPECT_EQ(d, kMinGifDelay);
  }
  EXPECT_TRUE(gif_frame_delays(0, {24, 1}).empty());
  EXPECT_THROW(gif_frame_delays(3, {0, 1}), std::invalid_argument);
}

// Each subimage's delay as OIIO's reader reports it (FramesPerSecond = 100 / delay).
std::vector<int> delays_read_back(const std::string& path, int& width) {
  std::vector<int> delays;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return delays;
  width = in->spec().width;
  for (int n = 0; in->seek_subimage(n, 0); ++n) {
    const OIIO::ParamValue* p = in->spec().find_attribute("FramesPerSecond", OIIO::TypeRational);
    if (!p) return {};
    const int* rate = static_cast<const int*>(p->data());
    delays.push_back(int(std::lround(100.0 * rate[1] / rate[0])));
  }
  return delays;
}

Image grey_frame(int width, int height, float v) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.pixels().size(); i += 4) {
    image.pixels()[i] = image.pixels()[i + 1] = image.pixels()[i + 2] = v;
    image.pixels()[i + 3] = 1.0f;
  }
  return image;
}

TEST(GifTiming, WrittenGifCarriesEachFramesDelay) {
  TempDir dir;
  const std::string path = dir.file("a.gif");
  write_animated_gif(path, 9, 5, 30, {24, 1},
                     [](int i) { return grey_frame(9, 5, float(i) / 30.0f); });
  int width = 0;
  const std::vector<int> delays = delays_read_back(path, width);
  EXPECT_EQ(width, 9);
  EXPECT_EQ(delays, gif_frame_delays(30, {24, 1}));
  EXPECT_EQ(std::accumulate(delays.begin(), delays.end(), 0), 125);  // 30 frames at 24 fps
  // NTSC's 30000/1001: 3.34 cs a frame, 100 frames 333.67 cs.
  write_animated_gif(path, 4, 4, 100, {30000, 1001},
                     [](int i) { return grey_frame(4, 4, float(i % 7) / 7.0f); });
  const std::vector<int> ntsc = delays_read_back(path, width);
  ASSERT_EQ(ntsc.size(), 100u);
  EXPECT_EQ(std::accumulate(ntsc.begin(), ntsc.end(), 0), 334);
}

TEST(GifTiming, CancelledGifLeavesNoFile) {
  TempDir dir;
  const std::string path = dir.file("a.gif");
  EXPECT_THROW(write_animated_gif(path, 4, 4, 10, {24, 1},
                                  [](int i) {
                                    if (i == 3) throw ImageIoError("cancelled");
                                    return grey_frame(4, 4, 0.5f);
                                  }),
               ImageIoError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(GifTiming, BlockWalkerRefusesWhatIsNotItsGif) {
  std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  const std::vector<int> one = {4};
  EXPECT_EQ(set_gif_frame_delays(text, one), "not a GIF file");
  // A one-frame 1×1 GIF: header, screen (no colour table), control block, image, trailer.
  const std::vector<std::uint8_t> gif = {
      'G',  'I',  'F',  '8',  '9', 'a', 1, 0, 1, 0,    0, 0, 0,                 // screen
      0x21, 0xF9, 4,    0,    7,   0,   0, 0,                                   // control: delay 7
      0x2C, 0,    0,    0,    0,   1,   0, 1, 0, 0x80, 0, 0, 0, 255, 255, 255,  // image, 2 colours
      2,    2,    0x4C, 0x01, 0,                                                // LZW data
      0x3B};
  std::vector<std::uint8_t> copy = gif;
  EXPECT_EQ(set_gif_frame_delays(copy, std::vector<int>{4, 4}),
            "the file has 1 frame(s), expected 2");
  EXPECT_EQ(copy, gif);
  EXPECT_EQ(set_gif_frame_delays(copy, one), "");
  EXPECT_EQ(copy[17], 4);
  EXPECT_EQ(copy[18], 0);
  copy.resize(30);
  EXPECT_EQ(set_gif_frame_delays(copy, one), "the file is truncated");
  std::vector<std::uint8_t> bare = gif;
  bare.erase(bare.begin() + 13, bare.begin() + 21);  // no control block
  EXPECT_EQ(set_gif_frame_delays(bare, one), "a frame without a graphic control block");
}

}  // namespace
}  // namespace morphox
