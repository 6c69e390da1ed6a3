// Image quality: the filters' frames against bilinear at 1080p / 32 vertices (same workload as
// BM_ForwardFrame1080p, silhouette antialiasing included), the same with the whole frame
// minified, and the aliasing of a squashed checkerboard against its box-filtered reference.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>

#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "scene/enum_names.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

std::string filter_label(Filter filter) {
  return std::string(enum_name(filter));
}

void BM_FilterFrame1080p(benchmark::State& state) {
  Scene scene = full_hd_scene(32);
  scene.sampling.filter = Filter(state.range(0));
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const Pose pose = non_affine_pose(scene.cage);
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels().data());
  }
  state.SetLabel(filter_label(scene.sampling.filter));
}
BENCHMARK(BM_FilterFrame1080p)
    ->Arg(int(Filter::bilinear))
    ->Arg(int(Filter::bicubic))
    ->Arg(int(Filter::ewa))
    ->Arg(int(Filter::adaptive))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// The same frame with the whole canvas minified: the source is (2·1920) × (1080·s_y) and the
// cage is the 1080p star scaled by (2, s_y), posed by the 1080p pose, so every output pixel
// covers about 2 × s_y texels. Arg 0: the filter; Arg 1: s_y = 2 (uniform 2×) or 1 (2× along x
// only, the anisotropic case).
void BM_FilterFrameMinified1080p(benchmark::State& state) {
  const double sy = double(state.range(1));
  Scene scene = full_hd_scene(32);
  const Pose pose = non_affine_pose(scene.cage);
  for (Vec2& v : scene.cage) v = {2.0 * v.x, sy * v.y};
  scene.canvas.size = std::array<int, 2>{1920, 1080};
  scene.sampling.filter = Filter(state.range(0));
  const PreparedScene prepared = prepare_scene(scene, gradient_image(3840, int(1080 * sy)));
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels().data());
  }
  state.SetLabel(filter_label(scene.sampling.filter) + (sy == 1.0 ? " 2x1" : " 2x2"));
}
BENCHMARK(BM_FilterFrameMinified1080p)
    ->ArgsProduct({{int(Filter::bilinear), int(Filter::ewa), int(Filter::adaptive)}, {2, 1}})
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
  double rms[3] = {0, 0, 0};
  const Filter filters[3] = {Filter::bilinear, Filter::ewa, Filter::adaptive};
  for (auto _ : state) {
    for (int k = 0; k < 3; ++k) {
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
  state.counters["rms_adaptive"] = rms[2];
  state.counters["bilinear_over_ewa"] = rms[0] / rms[1];
}
BENCHMARK(BM_SquashedCheckerboardAliasing)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace morphox::bench
