// Encoding one 4K half-float EXR frame with 1 or 2 encoder threads: the case of a single frame
// or the tail of a chunk, where render_sequence hands the idle threads to the encoder
// (FrameWriteSettings::encoder_threads). `write_frame` is morphox's own path (zip, the
// default); the OIIO-direct rows set the compression (zip, piz) and the same two thread knobs
// (the ImageBuf's threads and OpenEXR's pool, via OIIO's `exr_threads`), so their ratio is the
// encoder's alone.

#include <benchmark/benchmark.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

#include "renderer/image/image_io.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

namespace OIIO = OIIO_NAMESPACE;

constexpr int kWidth = 3840, kHeight = 2160;

std::string scratch_file(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "morphox-bench-threads";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

const Image& frame_4k() {
  static const Image image = gradient_image(kWidth, kHeight);
  return image;
}

// Args: encoder threads.
void BM_WriteFrameExr4kHalfZip(benchmark::State& state) {
  const Image& image = frame_4k();
  FrameWriteSettings settings{.depth = OutputDepth::half, .fps = {24, 1}};
  settings.encoder_threads = int(state.range(0));
  const std::string path = scratch_file("write_frame.exr");
  for (auto _ : state) write_frame(path, image, settings);
  state.counters["bytes"] = double(std::filesystem::file_size(path));
}
BENCHMARK(BM_WriteFrameExr4kHalfZip)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()  // CPU includes OpenEXR's pool threads
    ->UseRealTime();

// Args: compression (0 zip, 1 piz), encoder threads.
void BM_OiioEncodeExr4kHalf(benchmark::State& state) {
  configure_image_library();
  const char* compression = state.range(0) == 0 ? "zip" : "piz";
  const int threads = int(state.range(1));
  OIIO::ImageSpec spec(kWidth, kHeight, 4, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A"};
  spec.alpha_channel = 3;
  OIIO::ImageBuf buf(spec, const_cast<float*>(frame_4k().pixels().data()));
  buf.specmod().attribute("compression", compression);
  buf.set_write_format(OIIO::TypeDesc::HALF);
  const std::string path = scratch_file(std::string("oiio_") + compression + ".exr");
  for (auto _ : state) {
    buf.threads(threads);
    OIIO::attribute("exr_threads", threads > 1 ? threads : -1);
    if (!buf.write(path, OIIO::TypeUnknown, "openexr")) state.SkipWithError("write failed");
  }
  OIIO::attribute("exr_threads", -1);
  state.SetLabel(compression);
  state.counters["bytes"] = double(std::filesystem::file_size(path));
}
BENCHMARK(BM_OiioEncodeExr4kHalf)
    ->ArgNames({"piz", "threads"})  // piz:0 = zip
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()  // CPU includes OpenEXR's pool threads
    ->UseRealTime();

}  // namespace
}  // namespace morphox::bench
