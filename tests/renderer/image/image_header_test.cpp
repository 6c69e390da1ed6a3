// Image sizes from file headers without OpenImageIO (image_header.h): real PNG and OpenEXR
// files written by OIIO directly must give OIIO's own size; truncated, garbage and other
// formats give nothing (read_image_size then asks the module).

#include "renderer/image/image_header.h"

#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfMultiPartOutputFile.h>
#include <ImfOutputPart.h>
#include <ImfPartType.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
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
      std::optional<ImageSize> size;
      try {
        size = read_header_size(cut);
      } catch (const ImageIoError& e) {
        // An EXR cut inside an attribute's value: refused, naming it (as a value claiming
        // more than the file holds would be).
        EXPECT_NE(std::string(e.what()).find("more than the file holds"), std::string::npos)
            << e.what();
        some_prefix_failed = true;
        continue;
      }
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
          std::string("\5\0\0\0\0\0\0\0\4\0\0\0\1\0\0\0", 16),  // xMax < xMin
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

// `bytes` (an EXR) with the attribute `name` of `type`, claiming `size` bytes and holding
// `value`, inserted before the header's first attribute.
std::string with_attribute_first(const std::string& bytes, const std::string& name,
                                 const std::string& type, std::int32_t size,
                                 const std::string& value) {
  std::string size_bytes(4, '\0');
  for (int i = 0; i < 4; ++i) size_bytes[std::size_t(i)] = char(std::uint32_t(size) >> (8 * i));
  return bytes.substr(0, 8) + name + '\0' + type + '\0' + size_bytes + value + bytes.substr(8);
}

// fuzz_exr: OpenEXR allocates what an attribute's size claims before reading its value (and a
// string's it zeroes), and reads a fixed-size value's own size whatever the file says, so that
// the header OpenEXR reads is not the one walked by the sizes. A 1 KB file whose Software
// string claimed 2 GB cost 2.2 GB and 9 s, through OIIO, which the header reader left it to.
// Such headers are now refused naming the attribute, for the direct reader and OIIO alike.
TEST(ImageHeader, ExrHeadersOpenExrWouldReadOtherwiseOrBeyondTheFileAreRefused) {
  TempDir dir;
  const std::string base = dir.file("base.exr");
  write_with_oiio(base, OIIO::ImageSpec(9, 3, 4, OIIO::TypeDesc::HALF));
  const std::string bytes = bytes_of(base);
  const std::string channel = std::string("R\0", 2) + std::string(16, '\1');
  struct Case {
    std::string file, why;
  };
  const std::vector<Case> cases = {
      {with_attribute_first(bytes, "Software", "string", 0x7ffffff0, "x"),
       "attribute 'Software' (string) claims 2147483632 bytes, more than the file holds"},
      {with_attribute_first(bytes, "aspect", "float", 260, std::string(260, '\0')),
       "attribute 'aspect' (float) has 260 bytes, not 4"},
      {with_attribute_first(bytes, "extra", "chlist", 40, channel + std::string(22, '\0')),
       "attribute 'extra' (chlist) does not fill its 40 bytes"},
      {with_attribute_first(bytes, "names", "stringvector", 8, std::string("\7\0\0\0abcd", 8)),
       "attribute 'names' (stringvector) does not fill its 8 bytes"},
      {with_attribute_first(bytes, "weights", "floatvector", 6, std::string(6, '\0')),
       "attribute 'weights' (floatvector) has 6 bytes, not a multiple of 4"},
      {with_attribute_first(bytes, "odd", "opaque", -4, ""),
       "attribute 'odd' (opaque) has a negative size, -4"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = dir.file("bad" + std::to_string(i) + ".exr");
    write_bytes(path, cases[i].file);
    for (int reader = 0; reader < 3; ++reader) {
      try {
        if (reader == 0) (void)read_header_size(path);
        if (reader == 1) (void)read_image_size(path);  // `check`: not asking OIIO
        if (reader == 2) (void)read_source_image(path);
        ADD_FAILURE() << "case " << i << " was read by reader " << reader;
      } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ": not a readable OpenEXR file (its header's " + cases[i].why + ")")
            << "reader " << reader;
      }
    }
  }
  // Refused before anything is allocated for the 2 GB string.
  const std::int64_t grown = testing::peak_memory_growth(
      [&] { EXPECT_THROW(read_source_image(dir.file("bad0.exr")), ImageIoError); });
  if (!testing::kAddressSanitizer) EXPECT_LT(grown, std::int64_t(64) << 20);
  // The same attributes with their right sizes are read.
  const std::string fine = dir.file("fine.exr");
  write_bytes(fine, with_attribute_first(bytes, "Software", "string", 1, "x"));
  ASSERT_TRUE(read_header_size(fine));
  EXPECT_EQ(read_header_size(fine)->width, 9);
  write_bytes(fine, with_attribute_first(bytes, "extra", "chlist", 19, channel + '\0'));
  EXPECT_TRUE(read_header_size(fine));
  write_bytes(fine, with_attribute_first(bytes, "names", "stringvector", 8,
                                         std::string("\4\0\0\0abcd", 8)));
  EXPECT_TRUE(read_header_size(fine));
}

// fuzz_exr: a multi-part file's later headers, which OpenEXR reads as well, were not walked: an
// attribute claiming 2 GB in the second header of an 86-byte file was allocated.
TEST(ImageHeader, EveryHeaderOfAMultiPartExrIsChecked) {
  TempDir dir;
  // A real two-part file: its size is the first part's, as OIIO reports its first subimage.
  const std::string real = dir.file("parts.exr");
  {
    // Parts share their display window (OpenEXR requires it); their data windows differ.
    const Imath::Box2i display({0, 0}, {19, 9});
    std::vector<Imf::Header> headers = {Imf::Header(display, Imath::Box2i({0, 0}, {8, 2})),
                                        Imf::Header(display, display)};
    for (std::size_t i = 0; i < headers.size(); ++i) {
      headers[i].setName("part" + std::to_string(i));
      headers[i].setType(Imf::SCANLINEIMAGE);
      headers[i].channels().insert("R", Imf::Channel(Imf::FLOAT));
    }
    Imf::MultiPartOutputFile out(real.c_str(), headers.data(), int(headers.size()));
    std::vector<float> zeros(20 * 10, 0.0f);
    for (int i = 0; i < 2; ++i) {
      Imf::OutputPart part(out, i);
      const int width = i == 0 ? 9 : 20, height = i == 0 ? 3 : 10;
      Imf::FrameBuffer frame;
      frame.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(zeros.data()), sizeof(float),
                                   sizeof(float) * std::size_t(width)));
      part.setFrameBuffer(frame);
      part.writePixels(height);
    }
  }
  ASSERT_TRUE(read_header_size(real));
  EXPECT_EQ(read_header_size(real)->width, 9);
  EXPECT_EQ(read_header_size(real)->height, 3);
  EXPECT_EQ(oiio_size(real).width, 9);
  // Two headers, the second with a string claiming 2 GB, then the empty header ending them.
  auto le32 = [](std::uint32_t v) {
    return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
  };
  const std::string window = std::string("dataWindow\0box2i\0", 17) + le32(16) + le32(0) + le32(0) +
                             le32(8) + le32(2) + std::string(1, '\0');
  const std::string bomb = std::string("Software\0string\0", 16) + le32(0x7ffffff0) + "x";
  const std::string parts =
      std::string("\x76\x2f\x31\x01\x02\x10\0\0", 8) + window + bomb + std::string(2, '\0');
  const std::string path = dir.file("bomb.exr");
  write_bytes(path, parts);
  try {
    (void)read_header_size(path);
    ADD_FAILURE() << "read";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find("attribute 'Software' (string) claims 2147483632 bytes"),
              std::string::npos)
        << e.what();
  }
  // The same bytes as a single-part file: OpenEXR reads the first header only, and so does this.
  std::string single = parts;
  single[5] = '\0';
  write_bytes(path, single);
  ASSERT_TRUE(read_header_size(path));
  EXPECT_EQ(read_header_size(path)->width, 9);
}

// A dataWindow given twice is the last, as OpenEXR keeps the last (the first used to be taken,
// which the size limits were then checked on).
TEST(ImageHeader, AnExrDataWindowGivenTwiceIsTheLast) {
  TempDir dir;
  const std::string base = dir.file("base.exr");
  write_with_oiio(base, OIIO::ImageSpec(9, 3, 4, OIIO::TypeDesc::HALF));
  const std::string small_first =
      with_attribute_first(bytes_of(base), "dataWindow", "box2i", 16,
                           std::string("\0\0\0\0\0\0\0\0\1\0\0\0\1\0\0\0", 16));
  const std::string path = dir.file("twice.exr");
  write_bytes(path, small_first);
  const std::optional<ImageSize> size = read_header_size(path);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 9);
  EXPECT_EQ(size->height, 3);
  EXPECT_EQ(size->width, oiio_size(path).width);
  EXPECT_EQ(size->height, oiio_size(path).height);
}

}  // namespace
}  // namespace morphox
