// The direct EXR writer's failures: a file system that refuses the last bytes — the ones
// written while the file is closed (the stdio buffer's last flush and the offset table OpenEXR
// writes from its destructor, which would swallow the error) — is reported naming the file,
// like a failure in the middle of the pixels.

#include "renderer/image/exr_file.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfChromaticities.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStandardAttributes.h>

#include "renderer/image/image_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::TempDir;

// Writes `path` under a file-size limit of `limit` bytes in a child process (SIGXFSZ ignored,
// so write() fails with EFBIG) and exits 3 with the error on stderr, 0 if nothing failed. The
// child (a rerun of the test, death_test_style threadsafe) removes its own copy of the test's
// folder `dir` first: it leaves by _Exit, without destructors.
void write_limited(const std::string& path, const ExrWriteHeader& header,
                   const std::vector<ExrChannel>& channels, rlim_t limit, const TempDir& dir) {
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit fsize{limit, limit};
  setrlimit(RLIMIT_FSIZE, &fsize);
  int code = 0;
  try {
    write_exr(path, header, channels);
  } catch (const ImageIoError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = 3;
  }
  std::error_code ignored;
  std::filesystem::remove_all(dir.path(), ignored);
  std::_Exit(code);
}

TEST(ExrFile, FramesSayTheirPrimariesAndWhitePoint) {
  TempDir dir;
  const Image image = testing::pattern_image(8, 6);
  for (const OutputDepth depth : {OutputDepth::half, OutputDepth::float32}) {
    const std::string path = dir.file("frame.exr");
    FrameWriteSettings settings;
    settings.depth = depth;
    write_frame(path, image, settings);
    Imf::InputFile file(path.c_str());
    ASSERT_TRUE(Imf::hasChromaticities(file.header()));
    const Imf::Chromaticities c = Imf::chromaticities(file.header());
    // Rec. 709 / sRGB, D65 (ITU-R BT.709-6 table 1).
    EXPECT_FLOAT_EQ(c.red.x, 0.64f);
    EXPECT_FLOAT_EQ(c.red.y, 0.33f);
    EXPECT_FLOAT_EQ(c.green.x, 0.30f);
    EXPECT_FLOAT_EQ(c.green.y, 0.60f);
    EXPECT_FLOAT_EQ(c.blue.x, 0.15f);
    EXPECT_FLOAT_EQ(c.blue.y, 0.06f);
    EXPECT_FLOAT_EQ(c.white.x, 0.3127f);
    EXPECT_FLOAT_EQ(c.white.y, 0.3290f);
  }
}

TEST(ExrFileDeathTest, AFileSystemRefusingTheLastBytesIsReportedNamingTheFile) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  TempDir dir;
  const int w = 61, h = 37;
  std::vector<float> values(std::size_t(w) * h);
  std::uint32_t state = 99;
  for (float& v : values) {
    state = state * 1664525u + 1013904223u;
    v = float(state >> 8) / float(1u << 24);
  }
  ExrWriteHeader header;
  header.width = w;
  header.height = h;
  header.compression.format = Compression::Format::exr;
  header.compression.exr = ExrCompression::none;
  header.software = "morphox test";
  header.date_time = "2026:12:17 12:00:00";
  const std::vector<ExrChannel> channels = {{"Y", false, values.data(), 1}};
  const std::string whole = dir.file("whole.exr");
  write_exr(whole, header, channels);
  const auto size = rlim_t(std::filesystem::file_size(whole));
  ASSERT_GT(size, rlim_t(w) * h * 4);
  const std::string path = dir.file("limited.exr");
  // One byte short: only the final flush fails. Half: the pixels themselves.
  for (const rlim_t limit : {size - 1, size / 2}) {
    EXPECT_EXIT(write_limited(path, header, channels, limit, dir), ::testing::ExitedWithCode(3),
                "cannot write '.*limited\\.exr': File too large")
        << "limit " << limit << " of " << size;
  }
  // The full size is enough: the same writer then succeeds.
  EXPECT_EXIT(write_limited(path, header, channels, size, dir), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace morphox

namespace morphox {
namespace {

// Cryptomatte's way of writing its manifest: string attributes in the header, beside the ID
// channels as a float data layer, both read back exactly.
TEST(ExrFile, FramesCarryHeaderAttributesAndFloatLayers) {
  TempDir dir;
  const Image image = testing::pattern_image(5, 3);
  std::vector<float> ids(5 * 3 * 4);
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = std::ldexp(float(i) + 0.1f, -70);
  const std::vector<DataLayer> layers = {{"CryptoObject00", {"R", "G", "B", "A"}, ids}};
  const std::vector<HeaderAttribute> attributes = {
      {"cryptomatte/abc1234/name", "CryptoObject"},
      {"cryptomatte/abc1234/manifest", "{\"plate\":\"0123abcd\"}"}};
  const std::string path = dir.file("matte.exr");
  FrameWriteSettings settings;
  settings.depth = OutputDepth::half;
  ASSERT_TRUE(write_frame(path, image, settings, nullptr, layers, attributes));
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  for (const HeaderAttribute& a : attributes) {
    const auto* read = header.findTypedAttribute<Imf::StringAttribute>(a.name);
    ASSERT_NE(read, nullptr) << a.name;
    EXPECT_EQ(read->value(), a.value);
  }
  ASSERT_NE(header.channels().findChannel("CryptoObject00.R"), nullptr);
  EXPECT_EQ(header.channels().findChannel("CryptoObject00.R")->type, Imf::FLOAT);
  std::vector<float> back(ids.size());
  Imf::FrameBuffer frame;
  const char* names[] = {"CryptoObject00.R", "CryptoObject00.G", "CryptoObject00.B",
                         "CryptoObject00.A"};
  for (int c = 0; c < 4; ++c) {
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data() + c),
                                      4 * sizeof(float), 4 * sizeof(float) * 5));
  }
  file.setFrameBuffer(frame);
  file.readPixels(0, 2);
  EXPECT_EQ(back, ids);
}

TEST(ExrFile, AFrameSaysWhereItLiesOnItsCanvasAndItsColourLayersFollowTheDepth) {
  TempDir dir;
  const Image image = testing::pattern_image(5, 3);
  const std::vector<DataLayer> layers = {{"arm", {"R", "G", "B", "A"}, image.pixels(), true},
                                         {"arm.st", {"s", "t"}, std::vector<float>(30, 0.25f)}};
  const std::string path = dir.file("fit.exr");
  FrameWriteSettings settings;
  settings.depth = OutputDepth::half;
  settings.origin_x = -14;
  settings.origin_y = 7;
  ASSERT_TRUE(write_frame(path, image, settings, nullptr, layers));
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  EXPECT_EQ(header.dataWindow().min, Imath::V2i(-14, 7));
  EXPECT_EQ(header.dataWindow().max, Imath::V2i(-10, 9));
  EXPECT_EQ(header.displayWindow(), header.dataWindow());
  EXPECT_EQ(header.channels().findChannel("arm.R")->type, Imf::HALF);
  EXPECT_EQ(header.channels().findChannel("arm.st.s")->type, Imf::FLOAT);
  // The pixels are where the window says: the frame reads back as written.
  const Image back = read_image(path);
  ASSERT_EQ(back.width(), 5);
  EXPECT_NEAR(back.at(4, 2)[0], image.at(4, 2)[0], 1e-3);
  EXPECT_NEAR(back.at(0, 0)[3], image.at(0, 0)[3], 1e-3);
}

TEST(ExrFile, HeaderAttributesAreRefusedWhereTheyCannotGo) {
  TempDir dir;
  const Image image = testing::pattern_image(4, 4);
  const std::vector<HeaderAttribute> ours = {{"framesPerSecond", "24"}};
  EXPECT_THROW(write_frame(dir.file("a.exr"), image, {}, nullptr, {}, ours), ImageIoError);
  const std::vector<HeaderAttribute> fine = {{"note", "x"}};
  EXPECT_THROW(write_frame(dir.file("a.png"), image, {}, nullptr, {}, fine), ImageIoError);
  EXPECT_THROW(write_frame(dir.file("a.tif"), image, {}, nullptr, {}, fine), ImageIoError);
  // Nothing written, nothing left behind.
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace morphox
