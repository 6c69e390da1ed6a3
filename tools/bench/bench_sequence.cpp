// A whole 48-frame 1080p sequence to 8-bit PNG at the default compression (render + encode,
// frames in parallel) against OpenImageIO alone writing the same 48 images one after another at
// its own default (zlib level 6, adaptive filter); `bytes` sums each side's files. Both are
// measured in the same process so the ratio compares like with like.

#include <benchmark/benchmark.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

#include "renderer/image/image_io.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

// The summed size of the files `dir/<prefix>*.png`.
double png_bytes(const std::filesystem::path& dir, const std::string& prefix) {
  double bytes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.path().extension() == ".png") {
      bytes += double(entry.file_size());
    }
  }
  return bytes;
}

std::filesystem::path scratch_dir() {
  auto dir = std::filesystem::temp_directory_path() / "morphox-bench-sequence";
  std::filesystem::create_directories(dir);
  return dir;
}

void BM_Sequence48FramesPng(benchmark::State& state) {
  const Scene scene = full_hd_scene(32);
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const auto dir = scratch_dir();
  SequenceJob options;
  options.frames = scene.timeline.frames;
  options.output_pattern = (dir / "seq.####.png").string();
  options.existing = ExistingFiles::overwrite;
  for (auto _ : state) render_sequence(prepared, options);
  state.counters["frames"] = 48;
  state.counters["bytes"] = png_bytes(dir, "seq.");
}
BENCHMARK(BM_Sequence48FramesPng)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The reference: the 48 finished 8-bit frames, encoded by OIIO serially (no rendering).
void BM_OiioWrites48PngSerially(benchmark::State& state) {
  namespace OIIO = OIIO_NAMESPACE;
  configure_image_library();
  const Scene scene = full_hd_scene(32);
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const auto dir = scratch_dir();
  // Render and convert once outside the timing, then read the 8-bit frames back.
  std::vector<OIIO::ImageBuf> frames;
  for (int f = 1; f <= 48; ++f) {
    const std::string path = (dir / ("ref." + std::to_string(f) + ".png")).string();
    write_frame(path, render_frame(prepared, f), {});
    OIIO::ImageBuf buf(path);
    buf.read(0, 0, true, OIIO::TypeDesc::UINT8);
    frames.push_back(std::move(buf));
  }
  for (auto _ : state) {
    for (int f = 0; f < 48; ++f) {
      frames[f].write((dir / ("ref-out." + std::to_string(f) + ".png")).string());
    }
  }
  state.counters["frames"] = 48;
  state.counters["bytes"] = png_bytes(dir, "ref-out.");
}
BENCHMARK(BM_OiioWrites48PngSerially)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace morphox::bench
