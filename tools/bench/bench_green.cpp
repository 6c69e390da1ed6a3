// Green coordinates: precompute (mesh + φ/ψ table) and per-frame render time at 1080p with a
// 64-vertex cage, against mean value on the same cage, pose and mesh domain (exterior: clear)
// in the same run; and a partial cage with two open edges. Then the coordinates of single points
// for a 1024-vertex cage at 4K (time per point and edge), Green against mean value and against
// Green's edge-by-edge form.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "renderer/coordinates/green.h"
#include "renderer/coordinates/green_raw.h"
#include "renderer/coordinates/mean_value.h"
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
    benchmark::DoNotOptimize(frame.pixels().data());
  }
  state.SetLabel(variant_name(state.range(0)));
  const MapError e = measure_map_error(prepared, pose);
  state.counters["map_err_max_px"] = e.max_px;
}
BENCHMARK(BM_GreenFrame1080p)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

// range(0): 0 = mean value, 1 = green (blocked), 2 = green edge by edge (its scalar reference).
const char* point_variant_name(std::int64_t variant) {
  return variant == 0 ? "mean_value" : variant == 1 ? "green" : "green_edge_by_edge";
}

// 1024 vertices of alternating radius around the centre of a 4K frame, and a 63 × 63 grid of
// points 20 px apart inside it (the render cages of the scale scenes).
void BM_CoordinatesPerPoint1024(benchmark::State& state) {
  const int n = 1024;
  std::vector<Vec2> cage;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n, r = 864.0 * (i % 2 ? 0.95 : 1.05);
    cage.push_back({1920.0 + r * std::cos(a), 1080.0 + r * std::sin(a)});
  }
  std::vector<double> phi(n), psi(n);
  const std::int64_t variant = state.range(0);
  std::int64_t k = 0;
  for (auto _ : state) {
    const Vec2 eta{1920.0 + double(k % 63 - 31) * 20.0, 1080.0 + double(k / 63 % 63 - 31) * 20.0};
    ++k;
    if (variant == 0) {
      mean_value_coordinates(cage, eta, phi);
    } else if (variant == 1) {
      green_coordinates(cage, eta, phi, psi);
    } else {
      coordinates_detail::green_raw_edge_by_edge(cage, 1.0, eta, phi, psi);
    }
    benchmark::DoNotOptimize(phi.data());
    benchmark::DoNotOptimize(psi.data());
  }
  state.SetLabel(point_variant_name(variant));
  state.counters["ns_per_point_edge"] =
      benchmark::Counter(double(state.iterations()) * n * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CoordinatesPerPoint1024)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace morphox::bench
