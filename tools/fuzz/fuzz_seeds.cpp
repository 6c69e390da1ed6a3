// Writes the seeds of the fuzz targets that read files (run.sh calls it before fuzzing):
//   fuzz_seeds TARGET DIR    TARGET: image_header png exr coordinate_cache trace_cache
// Small valid files made by morphox's own writers (write_png, write_exr, the caches' stores)
// and, for PNG layouts and tags no writer of morphox makes, PNGs written byte by byte as the
// tests write them.

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfTiledOutputFile.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "renderer/cache/coordinate_cache.h"
#include "renderer/image/exr_file.h"
#include "renderer/image/png_file.h"
#include "renderer/render/prepare.h"
#include "renderer/trace/trace_cache.h"
#include "tests/renderer/image/handmade_png.h"
#include "tools/fuzz/fuzz_inputs.h"

namespace {

namespace fs = std::filesystem;
using namespace morphox;

constexpr int kWidth = 5, kHeight = 3;

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// A small image with alpha 0, 1 and between, and colour beyond [0, 1].
std::vector<float> rgba_pattern() {
  std::vector<float> v(std::size_t(kWidth * kHeight * 4));
  for (int i = 0; i < kWidth * kHeight; ++i) {
    v[std::size_t(4 * i)] = float(i) / 7.0f;
    v[std::size_t(4 * i + 1)] = float(i % 3) * 0.6f;
    v[std::size_t(4 * i + 2)] = i == 4 ? -0.25f : 0.5f;
    v[std::size_t(4 * i + 3)] = float(i % 4) / 3.0f;
  }
  return v;
}

void png_seeds(const fs::path& dir) {
  Compression compression;
  const std::vector<float> pattern = rgba_pattern();
  std::vector<std::uint8_t> rgba8(pattern.size());
  std::vector<std::uint16_t> rgba16(pattern.size());
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const float v = std::fmin(std::fmax(pattern[i], 0.0f), 1.0f);
    rgba8[i] = std::uint8_t(std::lround(v * 255.0f));
    rgba16[i] = std::uint16_t(std::lround(v * 65535.0f));
  }
  write_png((dir / "seed_rgba8.png").string(), kWidth, kHeight, 8, rgba8.data(), compression,
            "2000:01:01 00:00:00", {{"Software", "morphox"}, {"oiio:ColorSpace", "sRGB"}});
  compression.level = 9;
  compression.filter = PngFilter::paeth;
  write_png((dir / "seed_rgba16.png").string(), kWidth, kHeight, 16, rgba16.data(), compression,
            "2000:01:01 00:00:00", {{"oiio:ColorSpace", "sRGB"}});

  using testing::handmade_png;
  using testing::png_chunk;
  // Layouts and tags the reader expands or interprets (one row of filter byte + samples each).
  auto rows = [](int height, const std::string& row) {
    std::string all;
    for (int y = 0; y < height; ++y) all += '\0' + row;
    return all;
  };
  write_bytes(dir / "seed_grey8.png", handmade_png(3, 2, 8, 0, "", rows(2, "\x10\x80\xff")));
  write_bytes(dir / "seed_grey_alpha8.png",
              handmade_png(2, 2, 8, 4, "", rows(2, std::string("\x20\x00\xc0\x80", 4))));
  write_bytes(dir / "seed_grey16.png",
              handmade_png(2, 1, 16, 0, "", rows(1, std::string("\x01\x02\xff\xfe", 4))));
  write_bytes(dir / "seed_grey1.png", handmade_png(9, 2, 1, 0, "", rows(2, "\xa5\x80")));
  const std::string palette = png_chunk("PLTE", std::string("\xff\0\0\0\xff\0\0\0\xff", 9)) +
                              png_chunk("tRNS", std::string("\xff\x80\x00", 3));
  write_bytes(dir / "seed_palette4_trns.png",
              handmade_png(4, 2, 4, 3, palette, rows(2, std::string("\x01\x20", 2))));
  const std::string rgb(std::size_t(9 * 9 * 3), '\x40');
  write_bytes(dir / "seed_rgb8_interlaced.png",
              handmade_png(9, 9, 8, 2, "", testing::adam7_rows(9, 9, 3, rgb), 1));
  write_bytes(dir / "seed_rgb8_trns_gamma1.png",
              handmade_png(2, 1, 8, 2,
                           png_chunk("gAMA", testing::be32(100000)) +
                               png_chunk("tRNS", std::string("\0\0\0\x40\0\x80", 6)),
                           rows(1, std::string("\0\x40\x80\xff\xc0\x20", 6))));
  write_bytes(dir / "seed_srgb_chunk.png",
              handmade_png(1, 1, 8, 6, png_chunk("sRGB", std::string(1, '\0')),
                           rows(1, "\x11\x22\x33\x44")));
  write_bytes(dir / "seed_gamma18_text.png",
              handmade_png(1, 1, 8, 6,
                           png_chunk("gAMA", testing::be32(55556)) +
                               png_chunk("tEXt", std::string("oiio:ColorSpace\0Gamma1.8", 24)),
                           rows(1, "\x11\x22\x33\x44")));
}

void exr_seeds(const fs::path& dir) {
  const std::vector<float> pattern = rgba_pattern();
  ExrWriteHeader header;
  header.width = kWidth;
  header.height = kHeight;
  header.compression.format = Compression::Format::exr;
  header.software = "morphox";
  header.date_time = "2000:01:01 00:00:00";
  auto rgba = [&](bool half, bool alpha) {
    std::vector<ExrChannel> channels;
    const char* names[] = {"R", "G", "B", "A"};
    for (int c = 0; c < (alpha ? 4 : 3); ++c) {
      channels.push_back({names[c], half, pattern.data() + c, 4});
    }
    return channels;
  };
  const std::pair<ExrCompression, const char*> compressions[] = {
      {ExrCompression::none, "none"}, {ExrCompression::rle, "rle"},
      {ExrCompression::zips, "zips"}, {ExrCompression::zip, "zip"},
      {ExrCompression::piz, "piz"},   {ExrCompression::pxr24, "pxr24"},
      {ExrCompression::b44, "b44"},   {ExrCompression::b44a, "b44a"},
      {ExrCompression::dwaa, "dwaa"}, {ExrCompression::dwab, "dwab"}};
  for (const auto& [compression, name] : compressions) {
    header.compression.exr = compression;
    header.compression.level = 45;
    write_exr((dir / (std::string("seed_half_") + name + ".exr")).string(), header,
              rgba(true, true));
  }
  header.compression.exr = ExrCompression::zip;
  write_exr((dir / "seed_float.exr").string(), header, rgba(false, true));
  write_exr((dir / "seed_rgb.exr").string(), header, rgba(true, false));
  write_exr((dir / "seed_grey.exr").string(), header,
            std::vector<ExrChannel>{{"Y", true, pattern.data(), 4}});
  std::vector<ExrChannel> layered = rgba(true, true);
  layered.push_back({"P.x", false, pattern.data() + 1, 4});
  layered.push_back({"P.y", false, pattern.data() + 2, 4});
  const std::vector<HeaderAttribute> attributes = {{"cryptomatte/0/name", "object"}};
  header.attributes = attributes;
  write_exr((dir / "seed_layers.exr").string(), header, layered);

  // Tiled, which no writer of morphox makes but sources may be: through OpenEXR itself.
  Imf::Header tiled(kWidth, kHeight);
  tiled.setTileDescription(Imf::TileDescription(2, 2));
  tiled.channels().insert("A", Imf::Channel(Imf::FLOAT));
  tiled.channels().insert("G", Imf::Channel(Imf::FLOAT));
  tiled.channels().insert("R", Imf::Channel(Imf::FLOAT));
  tiled.channels().insert("B", Imf::Channel(Imf::FLOAT));
  Imf::FrameBuffer frame;
  auto* base = const_cast<char*>(reinterpret_cast<const char*>(pattern.data()));
  const char* names[] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), 4 * sizeof(float),
                                      4 * sizeof(float) * kWidth));
  }
  Imf::TiledOutputFile out((dir / "seed_tiled.exr").c_str(), tiled, 1);
  out.setFrameBuffer(frame);
  out.writeTiles(0, out.numXTiles() - 1, 0, out.numYTiles() - 1);
}

// Moves the entries a cache wrote into `cache` to `dir` as seed_<prefix><n>, then removes it.
void take_entries(const fs::path& cache, const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(cache)) {
    fs::rename(e.path(), dir / ("seed_" + prefix + std::to_string(n++)));
  }
  fs::remove(cache);
}

void coordinate_cache_seeds(const fs::path& dir) {
  const fs::path folder = dir / ".cache";
  int n = 0;
  for (const Scene& scene : fuzz::coordinate_cache_scenes()) {
    CoordinateCache cache{folder.string()};
    prepare_scene(scene, Image(fuzz::kCacheSource.width, fuzz::kCacheSource.height), &cache);
    if (!cache.stored) throw std::runtime_error("no entry stored: " + cache.store_error);
    take_entries(folder, dir, "scene" + std::to_string(n++) + "_");
  }
}

void trace_cache_seeds(const fs::path& dir) {
  const fs::path folder = dir / ".cache";
  const AlphaPlane alpha = fuzz::trace_cache_alpha();
  int n = 0;
  for (const TraceOptions& options : fuzz::trace_cache_options()) {
    TraceCacheOutcome outcome;
    trace_cage_cached(alpha, options, TraceCache{folder}, &outcome);
    if (!outcome.stored) throw std::runtime_error("no entry stored: " + outcome.store_error);
    take_entries(folder, dir, "options" + std::to_string(n++) + "_");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_seeds TARGET DIR\n");
    return 2;
  }
  const std::string target = argv[1];
  const fs::path dir = argv[2];
  try {
    fs::create_directories(dir);
    if (target == "png" || target == "image_header") png_seeds(dir);
    if (target == "exr" || target == "image_header") exr_seeds(dir);
    if (target == "coordinate_cache") coordinate_cache_seeds(dir);
    if (target == "trace_cache") trace_cache_seeds(dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_seeds %s: %s\n", target.c_str(), e.what());
    return 1;
  }
  return 0;
}
