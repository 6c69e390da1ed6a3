// Frame encoding alone: write_frame of one finished 1920 × 1080 frame per PNG zlib level and
// row filter, and per EXR compression method (half RGBA), on three plates. Each write is one
// frame on one thread (as render_sequence writes them); the file's size is the `bytes` counter.
// The defaults chosen from its table are explained in docs/scene-format.md, `output.compression`.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/output_format.h"
#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "scene/enum_names.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  return h ^ (h >> 15);
}

double unit(std::uint32_t h) {
  return (h & 0xffffff) / double(0xffffff);
}

// Smooth value noise in [0, 1] with lattice spacing `cell` pixels.
double value_noise(double x, double y, double cell, std::uint32_t seed) {
  const double fx = x / cell, fy = y / cell;
  const auto ix = std::uint32_t(std::floor(fx)), iy = std::uint32_t(std::floor(fy));
  const double tx = fx - std::floor(fx), ty = fy - std::floor(fy);
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = unit(hash(ix, iy, seed)), b = unit(hash(ix + 1, iy, seed));
  const double c = unit(hash(ix, iy + 1, seed)), d = unit(hash(ix + 1, iy + 1, seed));
  return (a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy;
}

// Photographic-like: a lit gradient, 1/f texture over five octaves (structure from 512 px down
// to 32 px) and per-pixel grain of about ±1.5 8-bit codes, as a camera plate has.
Image photo_plate(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double texture = 0.0, amplitude = 0.5;
      for (int octave = 0; octave < 5; ++octave, amplitude *= 0.5) {
        texture += amplitude * value_noise(x, y, 512.0 / (1 << octave), 7 + octave);
      }
      const double light = 0.25 + 0.6 * double(x) / width * (1.0 - 0.4 * double(y) / height);
      float* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) {
        const double tint = 0.8 + 0.2 * value_noise(x, y, 256.0, 31 + c);
        const double grain = (unit(hash(x, y, 101 + c)) - 0.5) * (3.0 / 255.0);
        const double display = std::clamp(light * texture * tint * 1.6 + grain, 0.0, 1.0);
        p[c] = float(std::pow(display, 2.2));  // stored linear
      }
      p[3] = 1.0f;
    }
  }
  return image;
}

// Flat colour: a few solid regions (blocks and a disc), as motion graphics or a matte painting's
// flats are.
Image flat_plate(int width, int height) {
  Image image(width, height);
  const float colours[4][3] = {
      {0.05f, 0.2f, 0.6f}, {0.8f, 0.35f, 0.05f}, {0.1f, 0.5f, 0.15f}, {0.9f, 0.9f, 0.85f}};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double dx = x - 0.6 * width, dy = y - 0.5 * height;
      const int region =
          dx * dx + dy * dy < 300.0 * 300.0 ? 3 : (x < width / 3 ? 0 : (y < height / 2 ? 1 : 2));
      float* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = colours[region][c];
      p[3] = 1.0f;
    }
  }
  return image;
}

// The renderer's own output: frame 24 of the 48-frame sequence of bench_sequence.cpp.
Image rendered_plate() {
  const Scene scene = full_hd_scene(32);
  return render_frame(prepare_scene(scene, gradient_image(1920, 1080)), 24);
}

const Image& plate(int which) {
  static const Image photo = photo_plate(1920, 1080);
  static const Image flat = flat_plate(1920, 1080);
  static const Image rendered = rendered_plate();
  return which == 0 ? photo : which == 1 ? flat : rendered;
}

const char* plate_name(int which) {
  return which == 0 ? "photo" : which == 1 ? "flat" : "render";
}

void encode(benchmark::State& state, const std::string& extension, const FrameWriteSettings& s) {
  configure_image_library();
  const Image& image = plate(int(state.range(0)));
  const auto dir = std::filesystem::temp_directory_path() / "morphox-bench-encoding";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / ("frame" + extension)).string();
  for (auto _ : state) write_frame(path, image, s);
  state.counters["bytes"] = double(std::filesystem::file_size(path));
  state.counters["ratio_raw"] =
      double(std::filesystem::file_size(path)) /
      (double(image.width()) * image.height() * 4 * (extension == ".png" ? 1 : 2));
  state.SetLabel(std::string(plate_name(int(state.range(0)))) + " " +
                 compression_name(*s.compression));
}

// Args: plate (0 photo, 1 flat, 2 render), zlib level, filter (PngFilter), strategy
// (ZlibStrategy).
void BM_EncodePng(benchmark::State& state) {
  const Compression c{Compression::Format::png, ExrCompression::zips, int(state.range(1)),
                      PngFilter(state.range(2)), ZlibStrategy(state.range(3))};
  encode(state, ".png", FrameWriteSettings{OutputDepth::uint8, {}, c});
}

void png_args(benchmark::internal::Benchmark* b) {
  const int standard = int(ZlibStrategy::standard);
  for (int plate = 0; plate < 3; ++plate) {
    // OIIO's own choice at every level (libpng's adaptive filter, zlib's default strategy).
    for (int level = 0; level <= 9; ++level)
      b->Args({plate, level, int(PngFilter::adaptive), standard});
    for (int level : {1, 2, 3, 6}) {
      for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::paeth}) {
        b->Args({plate, level, int(f), standard});
      }
    }
    for (PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::average,
                        PngFilter::paeth, PngFilter::adaptive}) {
      b->Args({plate, 1, int(f), int(ZlibStrategy::rle)});
    }
    b->Args({plate, 1, int(PngFilter::paeth), int(ZlibStrategy::huffman)});
    b->Args({plate, 1, int(PngFilter::paeth), int(ZlibStrategy::filtered)});
  }
}
BENCHMARK(BM_EncodePng)
    ->Apply(png_args)
    ->ArgNames({"plate", "level", "filter", "strategy"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

// Args: plate, method (ExrCompression), DWA level.
void BM_EncodeExr(benchmark::State& state) {
  const Compression c{Compression::Format::exr, ExrCompression(state.range(1)),
                      int(state.range(2))};
  encode(state, ".exr", FrameWriteSettings{OutputDepth::half, {}, c});
}

void exr_args(benchmark::internal::Benchmark* b) {
  for (int plate = 0; plate < 3; ++plate) {
    for (const EnumName<ExrCompression>& n : exr_compression_names) {
      b->Args({plate, int(n.value), exr_compression_has_level(n.value) ? 45 : 0});
    }
    b->Args({plate, int(ExrCompression::dwaa), 100});
  }
}
BENCHMARK(BM_EncodeExr)
    ->Apply(exr_args)
    ->ArgNames({"plate", "method", "level"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace morphox::bench
