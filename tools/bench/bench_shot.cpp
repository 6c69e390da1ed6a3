// A shot of 5 layers at 1080p: a static 1920 × 1080 plate and four 640 × 480 parts, each with a
// 32-vertex star cage (mean value, bilinear) squashing over 48 frames, one riding on another.
// The frame of the composite (Arg -1) against each layer rendered alone (Args 0–4,
// render --layer's frame); what compositing adds is the composite's median over the sum of
// the five layers' medians of one run:
//   build/tools/bench/morphox_bench --benchmark_filter=BM_ShotFrame1080p
//   --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//   --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>
#include <memory>
#include <string>

#include "renderer/image/image_io.h"
#include "renderer/render/shot_frame.h"
#include "scene/scene_io.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

std::string star_text(double cx, double cy, double outer, double inner) {
  std::string text = "[";
  for (int k = 0; k < 32; ++k) {
    const double angle = -kPi / 2 + k * kPi / 16;
    const double r = k % 2 == 0 ? outer : inner;
    text += (k ? ", [" : "[") + std::to_string(cx + r * std::cos(angle)) + ", " +
            std::to_string(cy + r * std::sin(angle)) + "]";
  }
  return text + "]";
}

// The shot, prepared once for every benchmark of this file.
const PreparedShot& shot() {
  static const std::unique_ptr<PreparedShot> prepared = [] {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("morphox-bench-shot-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    FrameWriteSettings exr;
    exr.depth = OutputDepth::half;
    write_frame((dir / "plate.exr").string(), gradient_image(1920, 1080), exr);
    write_frame((dir / "part.exr").string(), gradient_image(640, 480), exr);
    std::string text =
        "morphox: 1\ncanvas: {size: [1920, 1080], background: [0, 0, 0, 1]}\n"
        "timeline: {frames: 1-48}\nlayers:\n  - {name: plate, image: plate.exr}\n";
    const char* offsets[] = {"[100, 80]", "[700, 120]", "[1200, 500]", "[120, 200]"};
    for (int i = 0; i < 4; ++i) {
      text += "  - name: part" + std::to_string(i) +
              "\n    image: part.exr\n    offset: " + offsets[i] +
              "\n    cage: " + star_text(320, 240, 230, 110) +
              "\n    sampling: {filter: bilinear}\n"
              "    keys:\n      - {frame: 1, pose: rest}\n"
              "      - {frame: 48, pose: {scale: {by: [1.2, 0.8], pivot: [320, 470]}}}\n";
      if (i == 3) text += "    parent: part0\n";
    }
    SceneLoadResult loaded = load_scene_string(text, (dir / "shot.yaml").string(), dir.string());
    auto result =
        std::make_unique<PreparedShot>(prepare_layered_shot(loaded.scene, PrepareControl{}));
    std::filesystem::remove_all(dir);
    return result;
  }();
  return *prepared;
}

// Arg −1: the composite; 0–4: that layer alone.
void BM_ShotFrame1080p(benchmark::State& state) {
  const PreparedShot& prepared = shot();
  const int layer = int(state.range(0));
  const LayerSelection selection =
      layer < 0 ? LayerSelection{} : LayerSelection{std::size_t(layer)};
  for (auto _ : state) {
    Image image = render_shot_frame(prepared, 24.0, selection);
    benchmark::DoNotOptimize(image.pixels().data());
  }
  state.SetLabel(layer < 0 ? "composite of 5 layers" : prepared.layers[std::size_t(layer)].name);
}
BENCHMARK(BM_ShotFrame1080p)
    ->DenseRange(-1, 4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace morphox::bench
