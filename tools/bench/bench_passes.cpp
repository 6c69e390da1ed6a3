// Data passes: the frame of BM_ForwardFrame1080p's workload (1080p, 32-vertex star, bilinear) at
// the middle of its timeline, rendered with `output.passes: [rgba]` and with
// [rgba, st, coverage, motion] (render_frame_with_passes, no encoding). What the passes add is
// the ratio of the two medians of one run:
//   build/tools/bench/morphox_bench --benchmark_filter=BM_PassesFrame1080p
//   --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//   --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "renderer/render/frame_passes.h"
#include "renderer/render/prepare.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

// Arg 0: rgba only; 1: rgba with all three data passes.
void BM_PassesFrame1080p(benchmark::State& state) {
  Scene scene = full_hd_scene(32);
  const bool all = state.range(0) != 0;
  scene.output.passes = all ? std::vector<Pass>{Pass::rgba, Pass::st, Pass::coverage, Pass::motion}
                            : std::vector<Pass>{Pass::rgba};
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  for (auto _ : state) {
    RenderedFrame frame = render_frame_with_passes(prepared, 24.0);
    benchmark::DoNotOptimize(frame.rgba.pixels().data());
    benchmark::DoNotOptimize(frame.passes.st.data());
  }
  state.SetLabel(all ? "rgba st coverage motion" : "rgba");
  state.counters["triangles"] = double(prepared.mesh.triangles.size());
}
BENCHMARK(BM_PassesFrame1080p)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace morphox::bench
