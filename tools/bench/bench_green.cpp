// Green coordinates: precompute (mesh + φ/ψ table) and per-frame render time at 1080p with a
// 64-vertex cage, against mean value on the same cage, pose and mesh domain (exterior: clear)
// in the same run; and a partial cage with two open edges.

#include <benchmark/benchmark.h>

#include "renderer/inspect/map_error.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

// range(0): 0 = mean value, 1 = green, 2 = green with open edges 0 and 32.
Scene green_bench_scene(std::int64_t variant) {
  Scene scene = full_hd_scene(64, Exterior::clear);
  if (variant >= 1) scene.coordinates.method = CoordinateMethod::green;
  if (variant == 2) scene.coordinates.green.open_edges = {0, 32};
  return scene;
}

const char* variant_name(std::int64_t variant) {
  return variant == 0 ? "mean_value" : variant == 1 ? "green" : "green_open_edges";
}

void BM_GreenPrecompute1080p(benchmark::State& state) {
  const Scene scene = green_bench_scene(state.range(0));
  const Image source = gradient_image(1920, 1080);
  std::size_t vertices = 0;
  for (auto _ : state) {
    PreparedScene prepared = prepare_scene(scene, source);
    vertices = prepared.mesh.vertices.size();
    benchmark::DoNotOptimize(prepared.table.phi.data());
  }
  state.SetLabel(variant_name(state.range(0)));
  state.counters["mesh_vertices"] = double(vertices);
}
BENCHMARK(BM_GreenPrecompute1080p)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GreenFrame1080p(benchmark::State& state) {
  const Scene scene = green_bench_scene(state.range(0));
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const Pose pose = non_affine_pose(scene.cage);
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  state.SetLabel(variant_name(state.range(0)));
  const MapError e = measure_map_error(prepared, pose);
  state.counters["map_err_max_px"] = e.max_px;
}
BENCHMARK(BM_GreenFrame1080p)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace morphox::bench
