// Core renderer: precompute (mesh + coordinate table) and per-frame render time at 1080p with a
// 32-vertex cage, forward and inverse; the rendered map's error against exact MVC.

#include <benchmark/benchmark.h>

#include "renderer/inspect/map_error.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

void BM_Precompute1080p(benchmark::State& state) {
  const Scene scene = full_hd_scene(int(state.range(0)));
  const Image source = gradient_image(1920, 1080);
  std::size_t vertices = 0, triangles = 0;
  for (auto _ : state) {
    PreparedScene prepared = prepare_scene(scene, source);
    vertices = prepared.mesh.vertices.size();
    triangles = prepared.mesh.triangles.size();
    benchmark::DoNotOptimize(prepared.table.phi.data());
  }
  state.counters["mesh_vertices"] = double(vertices);
  state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_Precompute1080p)->Arg(32)->Unit(benchmark::kMillisecond)->UseRealTime();

// Times render_pose for the benchmark pose of `scene`; reports the map error and mesh size.
void time_forward_frames(benchmark::State& state, const Scene& scene) {
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const Pose pose = non_affine_pose(scene.cage);
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels().data());
  }
  const MapError e = measure_map_error(prepared, pose);
  state.counters["map_err_max_px"] = e.max_px;
  state.counters["map_err_median_px"] = e.median_px;
  state.counters["triangles"] = double(prepared.mesh.triangles.size());
}

void BM_ForwardFrame1080p(benchmark::State& state) {
  time_forward_frames(state, full_hd_scene(32));
}
BENCHMARK(BM_ForwardFrame1080p)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// Frame time against mesh density: the map tolerance (what refines a keyed scene's mesh) scaled
// by Arg/4 (4 = the default), to separate the per-triangle from the per-pixel cost.
void BM_ForwardFrame1080pDensity(benchmark::State& state) {
  Scene scene = full_hd_scene(32);
  scene.coordinates.mesh.map_tolerance *= double(state.range(0)) / 4.0;
  time_forward_frames(state, scene);
}
BENCHMARK(BM_ForwardFrame1080pDensity)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(5)
    ->Arg(8)
    ->Arg(16)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_InverseFrame1080p(benchmark::State& state) {
  Scene scene = full_hd_scene(32);
  scene.coordinates.mapping = Mapping::inverse;
  const PreparedScene prepared = prepare_scene(scene, gradient_image(1920, 1080));
  const Pose pose = non_affine_pose(scene.cage);
  for (auto _ : state) {
    Image frame = render_pose(prepared, pose);
    benchmark::DoNotOptimize(frame.pixels().data());
  }
}
BENCHMARK(BM_InverseFrame1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace morphox::bench
