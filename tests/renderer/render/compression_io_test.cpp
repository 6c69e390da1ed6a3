// Every output.compression value written by write_frame and read back with OpenImageIO directly:
// lossless ones give the same pixels, the lossy EXR methods stay within their tolerance, the
// file says which compression it holds, and rendering with 1 or 2 threads writes the same bytes.

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/output_format.h"
#include "core/parallel.h"
#include "renderer/image/image_io.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "scene/enum_names.h"
#include "scene/scene_defaults.h"
#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

namespace OIIO = OIIO_NAMESPACE;
using testing::TempDir;

// 40 × 24, smooth colour plus a hard edge and some transparency (premultiplied, in [0, 1]).
Image test_frame() {
  Image image(40, 24);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      float* p = image.at(x, y);
      const float a = x < 30 ? 1.0f : 0.5f;
      p[0] = a * float(x) / image.width();
      p[1] = a * float(y) / image.height();
      p[2] = a * ((x / 8 + y / 8) % 2 ? 0.9f : 0.1f);
      p[3] = a;
    }
  }
  return image;
}

struct ReadBack {
  std::vector<float> pixels;
  std::string compression;
  float dwa_level = 0.0f;
};

// The file's pixels as stored, and its compression attributes, read with OIIO directly.
ReadBack read_back(const std::string& path) {
  ReadBack r;
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return r;
  const OIIO::ImageSpec& spec = in->spec();
  r.compression = spec.get_string_attribute("compression");
  r.dwa_level = spec.get_float_attribute("openexr:dwaCompressionLevel", 0.0f);
  r.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data()));
  return r;
}

float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

TEST(CompressionIo, EveryExrMethodRoundTrips) {
  TempDir dir;
  const Image frame = test_frame();
  // `none` is the reference: the frame exactly as half.
  FrameWriteSettings settings{
      .depth = OutputDepth::half,
      .fps = {24, 1},
      .compression = Compression{Compression::Format::exr, ExrCompression::none}};
  ASSERT_TRUE(write_frame(dir.file("none.exr"), frame, settings));
  const std::vector<float> exact = read_back(dir.file("none.exr")).pixels;
  for (const EnumName<ExrCompression>& n : exr_compression_names) {
    for (int level :
         exr_compression_has_level(n.value) ? std::vector<int>{45, 200} : std::vector<int>{0}) {
      settings.compression = Compression{Compression::Format::exr, n.value, level};
      const std::string path = dir.file(std::string(n.name) + std::to_string(level) + ".exr");
      ASSERT_TRUE(write_frame(path, frame, settings));
      const ReadBack r = read_back(path);
      EXPECT_EQ(r.compression, n.name);
      if (exr_compression_has_level(n.value)) {
        EXPECT_EQ(r.dwa_level, float(level)) << n.name;
      }
      const float error = max_difference(r.pixels, exact);
      switch (n.value) {
        case ExrCompression::b44:
        case ExrCompression::b44a:
          EXPECT_LT(error, 0.02f) << n.name;  // 4×4 blocks of half with 6-bit deltas
          break;
        case ExrCompression::dwaa:
        case ExrCompression::dwab:
          EXPECT_LT(error, level <= 45 ? 0.03f : 0.1f) << n.name << ":" << level;
          break;
        default:  // lossless on half
          EXPECT_EQ(error, 0.0f) << n.name;
      }
    }
  }
}

TEST(CompressionIo, EveryPngSettingRoundTripsToTheSamePixels) {
  TempDir dir;
  const Image frame = test_frame();
  FrameWriteSettings settings;
  ASSERT_TRUE(write_frame(dir.file("default.png"), frame, settings));
  const std::vector<float> reference = read_back(dir.file("default.png")).pixels;
  ASSERT_FALSE(reference.empty());
  for (int level = 0; level <= 9; ++level) {
    for (const EnumName<PngFilter>& f : png_filter_names) {
      for (const EnumName<ZlibStrategy>& s : zlib_strategy_names) {
        const Compression c{Compression::Format::png, ExrCompression::zips, level, f.value,
                            s.value};
        settings.compression = c;
        const std::string path = dir.file(compression_name(c) + ".png");
        ASSERT_TRUE(write_frame(path, frame, settings));
        ASSERT_EQ(max_difference(read_back(path).pixels, reference), 0.0f) << compression_name(c);
      }
    }
  }
  // 16-bit too.
  settings.depth = OutputDepth::uint16;
  settings.compression = std::nullopt;
  ASSERT_TRUE(write_frame(dir.file("16.png"), frame, settings));
  settings.compression = Compression{Compression::Format::png, ExrCompression::zips, 9,
                                     PngFilter::paeth, ZlibStrategy::filtered};
  ASSERT_TRUE(write_frame(dir.file("16-9.png"), frame, settings));
  EXPECT_EQ(
      max_difference(read_back(dir.file("16-9.png")).pixels, read_back(dir.file("16.png")).pixels),
      0.0f);
}

TEST(CompressionIo, SettingsChangeTheBytesAndAnotherFormatsValueFallsBack) {
  TempDir dir;
  const Image frame = test_frame();
  FrameWriteSettings settings;
  write_frame(dir.file("default.png"), frame, settings);
  settings.compression = Compression{Compression::Format::png, ExrCompression::zips, 0};
  write_frame(dir.file("stored.png"), frame, settings);
  EXPECT_GT(std::filesystem::file_size(dir.file("stored.png")),
            std::filesystem::file_size(dir.file("default.png")));
  // An EXR value on a PNG path writes the PNG default, byte for byte.
  settings.compression = Compression{Compression::Format::exr, ExrCompression::piz};
  write_frame(dir.file("fallback.png"), frame, settings);
  EXPECT_EQ(testing::slurp(dir.file("fallback.png")), testing::slurp(dir.file("default.png")));
  // And a PNG value on an EXR path the EXR default.
  settings.compression = Compression{Compression::Format::png, ExrCompression::zips, 9};
  settings.depth = OutputDepth::half;
  write_frame(dir.file("fallback.exr"), frame, settings);
  EXPECT_EQ(read_back(dir.file("fallback.exr")).compression,
            compression_name(*default_compression(".exr")));
}

TEST(CompressionIo, SameBytesWithOneAndTwoThreads) {
  Scene scene = testing::make_scene({{2, 2}, {37, 3}, {36, 21}, {3, 20}});
  scene.timeline.frames = {1, 2, 3};
  for (const std::string compression : {"png:1:paeth:rle", "png:9:adaptive:default", "exr:zips",
                                        "exr:piz", "exr:dwaa:45", "exr:b44"}) {
    TempDir dir;
    const bool exr = compression.rfind("exr:", 0) == 0;
    scene.output.depth = exr ? OutputDepth::half : OutputDepth::uint8;
    const std::string value = compression.substr(4);
    // Loaded through the scene reader so the value is the one a user writes.
    const SceneLoadResult parsed = load_scene_string(
        testing::square_scene_head,
        {"output.path=a" + std::string(exr ? ".exr" : ".png"), "output.compression=" + value},
        "s.yaml", "/");
    ASSERT_TRUE(parsed.ok()) << compression;
    scene.output.path = parsed.scene.output.path;  // what the compression is resolved for
    scene.output.compression = parsed.scene.output.compression;
    const PreparedScene prepared = prepare_scene(scene, test_frame());
    ASSERT_EQ(prepared.settings.compression, scene.output.compression);
    SequenceJob options;
    options.frames = scene.timeline.frames;
    options.existing = ExistingFiles::overwrite;
    const std::string ext = exr ? ".exr" : ".png";
    for (int threads : {1, 2}) {
      ThreadLimit limit(threads);
      options.output_pattern = dir.file("t" + std::to_string(threads) + ".#" + ext);
      render_sequence(prepared, options);
    }
    for (int f : scene.timeline.frames) {
      const std::string one = testing::slurp(dir.file("t1." + std::to_string(f) + ext));
      ASSERT_FALSE(one.empty());
      EXPECT_EQ(one, testing::slurp(dir.file("t2." + std::to_string(f) + ext))) << compression;
    }
  }
}

}  // namespace
}  // namespace morphox
