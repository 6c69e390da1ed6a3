// Image quality: the ewa frame against bilinear at 1080p / 32 vertices (same workload as
// BM_ForwardFrame1080p, silhouette antialiasing included in both), and the aliasing of a
// squashed checkerboard against its box-filtered reference with each filter.

#include <benchmark/benchmark.h>

#include <cmath>

#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

void BM_FilterFrame1080p(benchmark::State& state) {
  Scene scene = full_hd_scene(32);
  scene.sampling.filter = Filter(state.range(0));
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const Pose pose = non_affine_pose(scene.cage);
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  state.SetLabel(state.range(0) == int(Filter::ewa) ? "ewa" : "bilinear");
}
BENCHMARK(BM_FilterFrame1080p)
    ->Arg(int(Filter::bilinear))
    ->Arg(int(Filter::ewa))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// A 1024 × 1024 checkerboard of 3-px cells squashed 8× (both axes) onto 128 × 128: RMS of the
// frame against the source box-averaged over each output pixel's 8 × 8 preimage.
void BM_SquashedCheckerboardAliasing(benchmark::State& state) {
  const int size = 1024, squash = 8, out = size / squash;
  Image source(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float* p = source.at(x, y);
      p[0] = p[1] = p[2] = float((x / 3 + y / 3) % 2);
      p[3] = 1.0f;
    }
  }
  Scene scene;
  scene.cage = {{0, 0}, {double(size), 0}, {double(size), double(size)}, {0, double(size)}};
  scene.coordinates.exterior = Exterior::clear;
  scene.canvas.size = std::array<int, 2>{out, out};
  scene.timeline.frames = {1};
  Pose pose;
  for (Vec2 v : scene.cage) pose.push_back((1.0 / squash) * v);
  double rms[2] = {0, 0};
  const Filter filters[2] = {Filter::bilinear, Filter::ewa};
  for (auto _ : state) {
    for (int k = 0; k < 2; ++k) {
      scene.sampling.filter = filters[k];
      const PreparedScene prepared = prepare_scene(scene, source);
      const Image frame = render_pose(prepared, pose);
      double sum = 0.0;
      for (int y = 0; y < out; ++y) {
        for (int x = 0; x < out; ++x) {
          double box = 0.0;
          for (int j = 0; j < squash; ++j) {
            for (int i = 0; i < squash; ++i) box += source.at(x * squash + i, y * squash + j)[0];
          }
          const double d = frame.at(x, y)[0] - box / (squash * squash);
          sum += d * d;
        }
      }
      rms[k] = std::sqrt(sum / (out * out));
    }
  }
  state.counters["rms_bilinear"] = rms[0];
  state.counters["rms_ewa"] = rms[1];
  state.counters["bilinear_over_ewa"] = rms[0] / rms[1];
}
BENCHMARK(BM_SquashedCheckerboardAliasing)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace morphox::bench
