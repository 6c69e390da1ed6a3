// Image sizes from file headers without OpenImageIO (image_header.h): real PNG and OpenEXR
// files written by OIIO directly must give OIIO's own size; truncated, garbage and other
// formats give nothing (read_image_size then asks the module).

#include "renderer/image/image_header.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "renderer/image/image_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// Writes a `spec`-shaped image of zeros to `path` with OIIO.
void write_with_oiio(const std::string& path, const OIIO::ImageSpec& spec) {
  std::vector<float> zeros(std::size_t(spec.width) * spec.height * spec.nchannels, 0.0f);
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec)) << path;
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, zeros.data())) << out->geterror();
  ASSERT_TRUE(out->close());
}

ImageSize oiio_size(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path;
  return in ? ImageSize{in->spec().width, in->spec().height} : ImageSize{};
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(ImageHeader, PngSizesMatchOiio) {
  TempDir dir;
  struct Case {
    int width, height, channels;
    OIIO::TypeDesc format;
  };
  for (const Case& c :
       {Case{1, 1, 4, OIIO::TypeDesc::UINT8}, Case{37, 5, 1, OIIO::TypeDesc::UINT8},
        Case{300, 1000, 3, OIIO::TypeDesc::UINT16}, Case{1920, 2, 2, OIIO::TypeDesc::UINT16}}) {
    const std::string path = dir.file("p" + std::to_string(c.width) + ".png");
    write_with_oiio(path, OIIO::ImageSpec(c.width, c.height, c.channels, c.format));
    const std::optional<ImageSize> size = read_header_size(path);
    ASSERT_TRUE(size) << path;
    EXPECT_EQ(size->width, c.width);
    EXPECT_EQ(size->height, c.height);
    EXPECT_EQ(size->width, oiio_size(path).width);
    EXPECT_EQ(size->height, oiio_size(path).height);
  }
}

TEST(ImageHeader, ExrSizeIsTheDataWindowAsOiioReportsIt) {
  TempDir dir;
  // Scanline half, tiled float, and a data window that does not start at the origin.
  OIIO::ImageSpec scanline(64, 17, 4, OIIO::TypeDesc::HALF);
  OIIO::ImageSpec tiled(100, 30, 3, OIIO::TypeDesc::FLOAT);
  tiled.tile_width = tiled.tile_height = 16;
  OIIO::ImageSpec offset(40, 20, 4, OIIO::TypeDesc::HALF);
  offset.x = -7;
  offset.y = 12;
  offset.full_width = 60;
  offset.full_height = 50;
  // Many attributes before dataWindow is reached are skipped by their sizes.
  OIIO::ImageSpec tagged(9, 3, 1, OIIO::TypeDesc::FLOAT);
  tagged.attribute("Software", std::string(3000, 'x'));
  tagged.attribute("compression", "piz");
  int n = 0;
  for (const OIIO::ImageSpec& spec : {scanline, tiled, offset, tagged}) {
    const std::string path = dir.file("e" + std::to_string(n++) + ".exr");
    write_with_oiio(path, spec);
    const std::optional<ImageSize> size = read_header_size(path);
    ASSERT_TRUE(size) << path;
    EXPECT_EQ(size->width, spec.width) << path;
    EXPECT_EQ(size->height, spec.height) << path;
    EXPECT_EQ(size->width, oiio_size(path).width) << path;
    EXPECT_EQ(size->height, oiio_size(path).height) << path;
  }
}

TEST(ImageHeader, TruncatedFilesGiveNothingOrTheRightSize) {
  TempDir dir;
  const std::string png = dir.file("t.png"), exr = dir.file("t.exr");
  write_with_oiio(png, OIIO::ImageSpec(33, 44, 4, OIIO::TypeDesc::UINT8));
  write_with_oiio(exr, OIIO::ImageSpec(55, 66, 4, OIIO::TypeDesc::HALF));
  for (const std::string& path : {png, exr}) {
    const std::string bytes = bytes_of(path);
    const ImageSize full = oiio_size(path);
    const std::string cut = dir.file("cut" + std::filesystem::path(path).extension().string());
    bool some_prefix_failed = false;
    for (std::size_t n = 0; n < std::min<std::size_t>(bytes.size(), 400); ++n) {
      write_bytes(cut, bytes.substr(0, n));
      const std::optional<ImageSize> size = read_header_size(cut);
      if (!size) {
        some_prefix_failed = true;
        continue;
      }
      // A prefix long enough to hold the size must give the right one.
      EXPECT_EQ(size->width, full.width) << path << " cut at " << n;
      EXPECT_EQ(size->height, full.height) << path << " cut at " << n;
    }
    EXPECT_TRUE(some_prefix_failed) << path;
    EXPECT_FALSE(read_header_size(cut + ".missing"));
  }
}

TEST(ImageHeader, GarbageAndOtherFormatsGiveNothing) {
  TempDir dir;
  const std::string png_signature = "\x89PNG\r\n\x1a\n";
  const std::string exr_magic = std::string("\x76\x2f\x31\x01", 4);
  const std::vector<std::string> garbage = {
      "",
      "not an image at all",
      png_signature + std::string("\0\0\0\x0dIHDX\0\0\0\1\0\0\0\1", 16),    // not IHDR
      png_signature + std::string("\0\0\0\x0dIHDR\0\0\0\0\0\0\0\1", 16),    // zero width
      png_signature + std::string("\0\0\0\x0dIHDR\x80\0\0\0\0\0\0\1", 16),  // width > 2^31 - 1
      exr_magic + std::string("\x03\0\0\0", 4),                             // unknown version
      exr_magic + std::string("\x02\0\0\0", 4) + std::string(300, 'a'),     // name never ends
      exr_magic + std::string("\x02\0\0\0", 4) + std::string("\0", 1),      // no attributes
      exr_magic + std::string("\x02\0\0\0dataWindow\0box2f\0\x10\0\0\0", 25) +
          std::string(16, '\0'),  // wrong type
      exr_magic + std::string("\x02\0\0\0dataWindow\0box2i\0\x10\0\0\0", 25) +
          std::string("\5\0\0\0\0\0\0\0\4\0\0\0\1\0\0\0", 16),          // xMax < xMin
      exr_magic + std::string("\x02\0\0\0a\0b\0\xff\xff\xff\xff", 12),  // negative size
  };
  for (std::size_t i = 0; i < garbage.size(); ++i) {
    const std::string path = dir.file("g" + std::to_string(i) + ".png");
    write_bytes(path, garbage[i]);
    EXPECT_FALSE(read_header_size(path)) << "case " << i;
  }
  // A JPEG has a size, but not one this reader knows: read_image_size asks the module.
  const std::string jpeg = dir.file("j.jpg");
  write_with_oiio(jpeg, OIIO::ImageSpec(21, 13, 3, OIIO::TypeDesc::UINT8));
  EXPECT_FALSE(read_header_size(jpeg));
  const ImageSize size = read_image_size(jpeg);
  EXPECT_EQ(size.width, 21);
  EXPECT_EQ(size.height, 13);
  EXPECT_THROW(read_image_size(dir.file("missing.png")), ImageIoError);
}

}  // namespace
}  // namespace morphox
