// The direct PNG/EXR path (libpng and OpenEXR, renderer/image/direct_io.h) against the OIIO
// module it stands in for: the same bytes written for every depth, compression and data
// layer, the same values read for every PNG layout and tag, byte-identical across encoder
// thread counts; other formats still go through the module.

#include "renderer/image/direct_io.h"
#include "core/output_format.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <OpenImageIO/imageio.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/image/image_module.h"
#include "tests/renderer/image/handmade_png.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::handmade_png;
using testing::png_chunk;
using testing::slurp;
using testing::TempDir;

const image_module::Table& oiio() {
  return image_module::table("compare with the OIIO module");
}

// Odd-sized, with every kind of pixel a render produces: smooth colour, alpha 0, 1 and in
// between, colour above 1 and below 0 (filters ring), colour under zero alpha.
Image test_frame() {
  Image image(67, 43);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      float* p = image.at(x, y);
      const float a = x < 5 ? 0.0f : x > 60 ? 1.0f : float(x % 17) / 16.0f;
      p[0] = a * float(x) / 66.0f;
      p[1] = a * float(y) / 42.0f;
      p[2] = a * 0.5f * (1.0f + std::sin(0.3f * float(x + y)));
      p[3] = a;
    }
  }
  image.at(3, 3)[0] = 0.25f;  // colour under zero alpha
  image.at(62, 5)[1] = 1.7f;
  image.at(62, 6)[2] = -0.1f;
  return image;
}

// 8 × 2, 4-bit palette of three colours, tRNS making them opaque, half and clear.
std::string palette_png() {
  const std::string palette =
      png_chunk("PLTE", std::string("\xff\x00\x00\x20\xc0\x40\x00\x00\xff", 9)) +
      png_chunk("tRNS", std::string("\xff\x80\x00", 3));
  const std::string rows4 =
      std::string("\0\x01\x20\x12\x00", 5) + std::string("\0\x21\x02\x10\x22", 5);
  return handmade_png(8, 2, 4, 3, palette, rows4);
}

FrameWriteSettings with_depth(OutputDepth depth) {
  FrameWriteSettings s;
  s.depth = depth;
  return s;
}

std::vector<float> layer_values(const Image& image, int channels) {
  std::vector<float> v(std::size_t(image.width()) * image.height() * channels);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(i % 1013) / 977.0f - 0.2f;
  return v;
}

void expect_same_bytes(const std::string& path, const Image& image, const FrameWriteSettings& s,
                       std::span<const DataLayer> layers = {}) {
  TempDir dir;
  const std::string ext = path.substr(path.rfind('.'));
  const std::string by_oiio = dir.file("oiio" + ext), direct = dir.file("direct" + ext);
  ASSERT_TRUE(oiio().write_frame(by_oiio, image, s, nullptr, layers));
  ASSERT_TRUE(direct_io::write_frame(direct, image, s, nullptr, layers));
  const std::string a = slurp(by_oiio), b = slurp(direct);
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << path << ": " << a.size() << " bytes by OIIO, " << b.size() << " direct";
}

TEST(DirectIo, PngBytesAreOiiosForEveryDepthAndCompression) {
  const Image image = test_frame();
  for (OutputDepth depth : {OutputDepth::uint8, OutputDepth::uint16}) {
    for (int level = 0; level <= 9; ++level) {
      for (const EnumName<PngFilter>& f : png_filter_names) {
        for (const EnumName<ZlibStrategy>& z : zlib_strategy_names) {
          if (level > 2 && (f.value != PngFilter::adaptive || z.value != ZlibStrategy::standard)) {
            continue;  // every filter and strategy at levels 0-2, the levels alone above
          }
          FrameWriteSettings s;
          s.depth = depth;
          s.compression =
              Compression{Compression::Format::png, ExrCompression::zips, level, f.value, z.value};
          expect_same_bytes(compression_name(*s.compression) + ".png", image, s);
        }
      }
    }
  }
}

TEST(DirectIo, ExrBytesAreOiiosForEveryDepthCompressionAndLayer) {
  const Image image = test_frame();
  const std::vector<float> st = layer_values(image, 2), coverage = layer_values(image, 1);
  const DataLayer layers[] = {{"st", {"s", "t"}, st}, {"coverage", {"A"}, coverage}};
  for (OutputDepth depth : {OutputDepth::half, OutputDepth::float32}) {
    for (const EnumName<ExrCompression>& c : exr_compression_names) {
      FrameWriteSettings s;
      s.depth = depth;
      s.fps = Rational{30000, 1001};
      s.compression = Compression{Compression::Format::exr, c.value,
                                  exr_compression_has_level(c.value) ? 45 : 0};
      expect_same_bytes(std::string(c.name) + ".exr", image, s);
      expect_same_bytes(std::string(c.name) + ".exr", image, s, layers);
      if (exr_compression_has_level(c.value)) {
        s.compression->level = 200;
        expect_same_bytes(std::string(c.name) + "200.exr", image, s, layers);
      }
    }
  }
  // Layers alone (no RGBA pass).
  const Image empty = Image::size_only(image.width(), image.height());
  expect_same_bytes("layers.exr", empty, with_depth(OutputDepth::half), layers);
}

TEST(DirectIo, BytesDoNotDependOnEncoderThreads) {
  TempDir dir;
  Image image(640, 300);
  for (std::size_t i = 0; i < image.pixels().size(); ++i)
    image.pixels()[i] = float(i % 701) / 700.0f;
  for (const char* name : {"a.exr", "a.png"}) {
    std::string first;
    for (int threads : {1, 2, 4, 1}) {
      FrameWriteSettings s;
      s.depth = std::string(name) == "a.exr" ? OutputDepth::half : OutputDepth::uint8;
      s.encoder_threads = threads;
      const std::string path = dir.file(std::to_string(threads) + name);
      ASSERT_TRUE(write_frame(path, image, s));
      if (first.empty()) first = slurp(path);
      EXPECT_TRUE(slurp(path) == first) << name << " with " << threads << " threads";
    }
  }
}

// Writes a PNG with OIIO: `channels` of `depth` bits, values (x·7 + y·13 + c·50) mod 2^depth,
// tagged `colour_space` (OIIO writes sRGB or gAMA chunks for it; "" = untagged).
std::string write_test_png(const TempDir& dir, const std::string& name, int channels, int depth,
                           const std::string& colour_space) {
  const std::string path = dir.file(name);
  const int w = 23, h = 11;
  const OIIO::TypeDesc type = depth == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(w, h, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!colour_space.empty()) spec.attribute("oiio:ColorSpace", colour_space);
  std::vector<std::uint16_t> values(std::size_t(w) * h * channels);
  const int modulus = depth == 16 ? 65536 : 256;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < channels; ++c) {
        values[(std::size_t(y) * w + x) * channels + c] =
            std::uint16_t((x * 7 * (depth == 16 ? 257 : 1) + y * 13 + c * 50) % modulus);
      }
    }
  }
  auto out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec));
  EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, values.data()));
  EXPECT_TRUE(out->close());
  return path;
}

void expect_same_pixels(const std::string& path, const std::string& colour_space = "") {
  const Image by_oiio = oiio().read_source_image(path, colour_space);
  const std::optional<Image> direct = direct_io::read_source_image(path, colour_space);
  ASSERT_TRUE(direct) << path << " left to OIIO";
  ASSERT_EQ(direct->width(), by_oiio.width());
  ASSERT_EQ(direct->height(), by_oiio.height());
  int differ = 0;
  for (std::size_t i = 0; i < by_oiio.pixels().size(); ++i) {
    differ += std::memcmp(&by_oiio.pixels()[i], &direct->pixels()[i], sizeof(float)) != 0;
  }
  EXPECT_EQ(differ, 0) << path << " '" << colour_space << "': values differing from OIIO's";
}

TEST(DirectIo, PngValuesAreOiiosForEveryLayoutAndTag) {
  TempDir dir;
  for (int channels = 1; channels <= 4; ++channels) {
    for (int depth : {8, 16}) {
      for (const char* tag : {"", "sRGB", "linear", "Gamma2.2", "Gamma1.8"}) {
        const std::string name =
            std::to_string(channels) + "-" + std::to_string(depth) + "-" + tag + ".png";
        const std::string path = write_test_png(dir, name, channels, depth, tag);
        expect_same_pixels(path);
        for (const char* space : {"linear", "sRGB", "Rec709", "Gamma2.4"}) {
          expect_same_pixels(path, space);
        }
      }
    }
  }
}

TEST(DirectIo, PalettesLowBitDepthsAndTransparencyReadAsOiio) {
  TempDir dir;
  std::ofstream(dir.file("palette.png"), std::ios::binary) << palette_png();
  expect_same_pixels(dir.file("palette.png"));
  // 2-bit grey with a tRNS key (grey level 2 transparent), tagged gAMA 1/2.2.
  const std::string grey =
      png_chunk("tRNS", std::string("\0\x02", 2)) + png_chunk("gAMA", testing::be32(45455));
  const std::string rows2 = std::string("\0\x1b\xe4", 3) + std::string("\0\xe4\x1b", 3);
  std::ofstream(dir.file("grey2.png"), std::ios::binary) << handmade_png(8, 2, 2, 0, grey, rows2);
  expect_same_pixels(dir.file("grey2.png"));
  expect_same_pixels(dir.file("grey2.png"), "sRGB");
}

TEST(DirectIo, InterlacedPngsReadAsTheirProgressiveTwins) {
  TempDir dir;
  // 13 × 11 (every Adam7 pass non-empty and ragged), 8-bit RGBA and 16-bit grey.
  const int w = 13, h = 11;
  for (const auto& [depth, colour_type, pixel_bytes] :
       {std::array<int, 3>{8, 6, 4}, std::array<int, 3>{16, 0, 2}}) {
    std::string pixels;
    for (int i = 0; i < w * h * pixel_bytes; ++i) pixels += char((i * 37 + i / 7) & 0xff);
    std::string progressive;
    for (int y = 0; y < h; ++y) {
      progressive += '\0';
      progressive += pixels.substr(std::size_t(y) * w * pixel_bytes, std::size_t(w) * pixel_bytes);
    }
    const std::string name = std::to_string(depth) + ".png";
    std::ofstream(dir.file("adam7-" + name), std::ios::binary) << handmade_png(
        w, h, depth, colour_type, "", testing::adam7_rows(w, h, pixel_bytes, pixels), 1);
    std::ofstream(dir.file("plain-" + name), std::ios::binary)
        << handmade_png(w, h, depth, colour_type, "", progressive);
    expect_same_pixels(dir.file("adam7-" + name));
    const std::optional<Image> interlaced =
        direct_io::read_source_image(dir.file("adam7-" + name), "");
    const std::optional<Image> plain = direct_io::read_source_image(dir.file("plain-" + name), "");
    ASSERT_TRUE(interlaced && plain) << name;
    EXPECT_TRUE(std::ranges::equal(interlaced->pixels(), plain->pixels())) << name;
  }
}

TEST(DirectIo, ExrValuesAreOiios) {
  TempDir dir;
  const Image image = test_frame();
  for (OutputDepth depth : {OutputDepth::half, OutputDepth::float32}) {
    const std::string path = dir.file(std::to_string(int(depth)) + ".exr");
    ASSERT_TRUE(write_frame(path, image, with_depth(depth)));
    expect_same_pixels(path);
    expect_same_pixels(path, "linear");
  }
  // RGB, grey, and a data window away from the display window, written by OIIO.
  for (const std::vector<std::string>& names :
       {std::vector<std::string>{"R", "G", "B"}, std::vector<std::string>{"Y"}}) {
    const std::string path = dir.file(names[0] + std::to_string(names.size()) + ".exr");
    OIIO::ImageSpec spec(9, 5, int(names.size()), OIIO::TypeDesc::HALF);
    spec.channelnames = names;
    spec.x = 1000;
    spec.y = -700;
    std::vector<float> values(std::size_t(9 * 5) * names.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = float(i) / 7.0f;
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
    ASSERT_TRUE(out->close());
    expect_same_pixels(path);
  }
}

// The encoders and decoders poll their cancellation flag every few dozen rows: set, a write
// returns false with nothing left (no frame, no temp file) and a read throws Cancelled, for
// 8- and 16-bit PNG and for EXR; unset, they work as without one.
TEST(DirectIo, ACancelFlagStopsReadsAndWritesLeavingNoFile) {
  TempDir dir;
  const Image image = test_frame();
  std::atomic<bool> cancel{false};
  for (const auto& [name, depth] :
       {std::pair{"a.png", OutputDepth::uint8}, std::pair{"b.png", OutputDepth::uint16},
        std::pair{"c.exr", OutputDepth::half}}) {
    SCOPED_TRACE(name);
    FrameWriteSettings settings;
    settings.depth = depth;
    cancel = true;
    EXPECT_FALSE(direct_io::write_frame(dir.file(name), image, settings, &cancel, {}));
    EXPECT_TRUE(testing::files_in(dir.path()).empty());
    cancel = false;
    ASSERT_TRUE(direct_io::write_frame(dir.file(name), image, settings, &cancel, {}));
    cancel = true;
    EXPECT_THROW(direct_io::read_source_image(dir.file(name), "", &cancel), Cancelled);
    EXPECT_THROW(direct_io::read_source_alpha(dir.file(name), "", &cancel), Cancelled);
    cancel = false;
    EXPECT_EQ(
        testing::max_abs_difference(*direct_io::read_source_image(dir.file(name), "", &cancel),
                                    *direct_io::read_source_image(dir.file(name), "")),
        0.0);
    std::filesystem::remove(dir.file(name));
  }
}

TEST(DirectIo, LeavesOtherFormatsAndColourSpacesToOiio) {
  TempDir dir;
  const Image image = test_frame();
  EXPECT_FALSE(direct_io::writes("a.tif"));
  EXPECT_FALSE(direct_io::writes("a.jpg"));
  EXPECT_TRUE(direct_io::writes("a.PNG"));
  ASSERT_TRUE(write_frame(dir.file("a.tif"), image, {}));
  EXPECT_TRUE(image_module::loaded());
  EXPECT_FALSE(direct_io::read_source_image(dir.file("a.tif"), ""));
  const Image tif = read_source_image(dir.file("a.tif"));  // through the module
  EXPECT_EQ(tif.width(), image.width());
  const std::string png = write_test_png(dir, "a.png", 3, 8, "");
  EXPECT_FALSE(direct_io::read_source_image(png, "ACEScg"));  // an OpenColorIO name
  EXPECT_FALSE(direct_io::knows_colour_space("ACEScg"));
  EXPECT_TRUE(direct_io::knows_colour_space("Gamma2.2"));
}

TEST(DirectIo, ReadsByContentWhateverTheExtension) {
  TempDir dir;
  const std::string png = write_test_png(dir, "a.png", 4, 8, "");
  const std::string misnamed = dir.file("really_a_png.exr");
  std::filesystem::copy_file(png, misnamed);
  const std::optional<Image> image = direct_io::read_source_image(misnamed, "");
  ASSERT_TRUE(image);
  EXPECT_EQ(image->width(), 23);
  expect_same_pixels(misnamed);
}

// The stream forms (what the path forms read, and what tools/fuzz feeds) read a file from the
// stream's position, whatever comes before it: positions inside an EXR are its own.
TEST(DirectIo, StreamsAreReadFromTheirPositionAsFilesAre) {
  TempDir dir;
  const std::string png = write_test_png(dir, "a.png", 4, 16, "Gamma2.2");
  const std::string exr = dir.file("a.exr");
  ASSERT_TRUE(write_frame(exr, test_frame(), with_depth(OutputDepth::half)));
  for (const std::string& path : {png, exr}) {
    const std::optional<Image> from_file = direct_io::read_source_image(path, "");
    const std::optional<AlphaPlane> alpha_from_file = direct_io::read_source_alpha(path, "");
    ASSERT_TRUE(from_file && alpha_from_file) << path;
    const std::string junk = "not part of the file";
    std::istringstream in(junk + slurp(path));
    in.seekg(std::streamoff(junk.size()));
    const std::optional<Image> from_stream = direct_io::read_source_image(in, path, "");
    ASSERT_TRUE(from_stream) << path;
    EXPECT_EQ(from_stream->width(), from_file->width());
    EXPECT_EQ(from_stream->height(), from_file->height());
    EXPECT_TRUE(std::equal(from_stream->pixels().begin(), from_stream->pixels().end(),
                           from_file->pixels().begin()))
        << path;
    in.clear();
    in.seekg(std::streamoff(junk.size()));
    const std::optional<AlphaPlane> alpha = direct_io::read_source_alpha(in, path, "");
    ASSERT_TRUE(alpha) << path;
    EXPECT_EQ(alpha->alpha, alpha_from_file->alpha) << path;
    // Cut short, the stream fails as the file does, naming the name given.
    const std::string bytes = slurp(path);
    std::istringstream cut(bytes.substr(0, bytes.size() - 30));
    try {
      (void)direct_io::read_source_image(cut, "named.img", "");
      ADD_FAILURE() << path << " cut short was read";
    } catch (const ImageIoError& e) {
      EXPECT_TRUE(std::string(e.what()).starts_with("named.img: not a readable")) << e.what();
    }
  }
}

// read_source_alpha is read_source_image's alpha channel, value for value, whichever path reads
// the file: PNGs of every layout, depth and tag (a row at a time), interlaced and palette
// PNGs, EXRs with and without A, colour spaces the direct path leaves to OIIO, other formats.
void expect_same_alpha(const std::string& path, const std::string& colour_space = "") {
  const Image image = read_source_image(path, colour_space);
  const AlphaPlane alpha = read_source_alpha(path, colour_space);
  ASSERT_EQ(alpha.width, image.width()) << path;
  ASSERT_EQ(alpha.height, image.height()) << path;
  ASSERT_EQ(alpha.alpha.size(), std::size_t(image.width()) * std::size_t(image.height()));
  int differ = 0;
  for (std::size_t i = 0; i < alpha.alpha.size(); ++i) {
    differ += std::memcmp(&alpha.alpha[i], &image.pixels()[4 * i + 3], sizeof(float)) != 0;
  }
  EXPECT_EQ(differ, 0) << path << " '" << colour_space << "': alpha values differing";
}

TEST(DirectIo, TheAlphaPlaneIsTheImagesAlpha) {
  TempDir dir;
  for (int channels = 1; channels <= 4; ++channels) {
    for (int depth : {8, 16}) {
      const std::string name = "a" + std::to_string(channels) + "-" + std::to_string(depth);
      const std::string path = write_test_png(dir, name + ".png", channels, depth, "Gamma2.2");
      expect_same_alpha(path);
      expect_same_alpha(path, "linear");
      EXPECT_TRUE(direct_io::read_source_alpha(path, "")) << path << " left to OIIO";
    }
  }
  // Interlaced (held whole while read), and a palette with transparency.
  const int w = 13, h = 11;
  std::string pixels;
  for (int i = 0; i < w * h * 4; ++i) pixels += char((i * 37 + i / 7) & 0xff);
  std::ofstream(dir.file("adam7.png"), std::ios::binary)
      << handmade_png(w, h, 8, 6, "", testing::adam7_rows(w, h, 4, pixels), 1);
  expect_same_alpha(dir.file("adam7.png"));
  std::ofstream(dir.file("palette.png"), std::ios::binary) << palette_png();
  expect_same_alpha(dir.file("palette.png"));
  // EXR with A in half and float, and without A (1 there).
  for (OutputDepth depth : {OutputDepth::half, OutputDepth::float32}) {
    const std::string path = dir.file("a" + std::to_string(int(depth)) + ".exr");
    ASSERT_TRUE(write_frame(path, test_frame(), with_depth(depth)));
    expect_same_alpha(path);
    EXPECT_TRUE(direct_io::read_source_alpha(path, ""));
  }
  const std::string rgb = dir.file("rgb.exr");
  OIIO::ImageSpec spec(9, 5, 3, OIIO::TypeDesc::HALF);
  std::vector<float> values(9 * 5 * 3, 0.25f);
  auto out = OIIO::ImageOutput::create(rgb);
  ASSERT_TRUE(out && out->open(rgb, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
  ASSERT_TRUE(out->close());
  expect_same_alpha(rgb);
  // Another format goes through the module, and so would an OpenColorIO name.
  ASSERT_TRUE(write_frame(dir.file("a.tif"), test_frame(), {}));
  EXPECT_FALSE(direct_io::read_source_alpha(dir.file("a.tif"), ""));
  expect_same_alpha(dir.file("a.tif"));
  const std::string png = write_test_png(dir, "b.png", 4, 8, "");
  EXPECT_FALSE(direct_io::read_source_alpha(png, "ACEScg"));
  expect_same_alpha(png, "Rec709");
}

TEST(DirectIo, TheAlphaPlaneFailsWhereTheImageFails) {
  TempDir dir;
  const std::string png = write_test_png(dir, "whole.png", 3, 8, "");  // no alpha: all 1
  std::string bytes = slurp(png);
  std::ofstream(dir.file("cut.png"), std::ios::binary) << bytes.substr(0, bytes.size() - 30);
  EXPECT_THROW(read_source_image(dir.file("cut.png")), ImageIoError);
  EXPECT_THROW(read_source_alpha(dir.file("cut.png")), ImageIoError);
  EXPECT_THROW(read_source_alpha(dir.file("missing.png")), ImageIoError);
}

// fuzz_png: a PNG whose header claims far more pixels than the file holds had its whole pixel
// buffer zeroed before libpng found the data short (a 90-byte file claiming 248 x 196617
// interlaced RGB pixels: 150 MB and 0.9 s; 2 GiB at the size limit). The buffer is now left
// untouched until libpng writes it.
TEST(DirectIo, AHeaderClaimingMorePixelsThanTheFileHoldsTouchesNoMemoryForThem) {
  TempDir dir;
  for (int interlace : {0, 1}) {
    // 16384 x 16384 RGBA at 16 bits, the largest size read at all: 2 GiB of samples.
    const std::string path = dir.file("claims" + std::to_string(interlace) + ".png");
    std::ofstream(path, std::ios::binary)
        << handmade_png(16384, 16384, 16, 6, "", std::string(64, '\0'), interlace);
    for (bool alpha : {false, true}) {
      const std::int64_t grown = testing::peak_memory_growth([&] {
        if (alpha) {
          EXPECT_THROW(direct_io::read_source_alpha(path, ""), ImageIoError);
        } else {
          EXPECT_THROW(direct_io::read_source_image(path, ""), ImageIoError);
        }
      });
      if (!testing::kAddressSanitizer) {
        EXPECT_LT(grown, std::int64_t(64) << 20) << "interlace " << interlace << " alpha " << alpha;
      }
    }
  }
}

// fuzz_png: a chunk claiming more bytes than the file holds (a tEXt chunk of 771 MB in a
// 310-byte file) had libpng allocate and zero the claimed length before reading it: Debian's
// libpng applies no limit to it (760 MB and 2.8 s). The reader now refuses such a chunk as it
// reads its header, before it as after the pixels.
TEST(DirectIo, AChunkRunningPastTheEndOfTheFileIsRefusedBeforeLibpngAllocatesIt) {
  TempDir dir;
  const std::string huge_text = testing::be32(771751956) + "tEXt" + "oiio:ColorSpace";
  const std::string whole = handmade_png(2, 1, 8, 6, "", std::string("\0\1\2\3\4\5\6\7\x08", 9));
  const std::size_t iend = whole.size() - 12;
  const std::string before = whole.substr(0, 33) + huge_text;   // after IHDR
  const std::string after = whole.substr(0, iend) + huge_text;  // after IDAT
  for (const std::string& bytes : {before, after}) {
    const std::string path = dir.file("text.png");
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    const std::int64_t grown = testing::peak_memory_growth([&] {
      try {
        (void)direct_io::read_source_image(path, "");
        ADD_FAILURE() << "read";
      } catch (const ImageIoError& e) {
        EXPECT_NE(std::string(e.what()).find("a chunk runs past the end of the file"),
                  std::string::npos)
            << e.what();
      }
    });
    EXPECT_LT(grown, std::int64_t(64) << 20);
  }
  std::ofstream(dir.file("whole.png"), std::ios::binary) << whole;
  EXPECT_TRUE(direct_io::read_source_image(dir.file("whole.png"), ""));
}

}  // namespace
}  // namespace morphox
