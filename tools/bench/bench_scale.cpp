// Scale: prepare time, per-frame time, mesh size, table bytes and peak memory of a zig-zag ring
// of n vertices (radii 0.4·min(w, h)·(1 ± 0.05)) morphing to its circle, against n at 1080p
// and against the plate size at n = 64, for each coordinate method, and the 4K / n = 1024 case
// (docs/performance.md, scale rows). Peak memory is the process's (getrusage), so run one case per
// process:
//   morphox_bench --benchmark_format=json
//     --benchmark_filter='scale_case/mean_value_clear/n:1024/plate:1080/'

#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "morphox/diagnostic.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

struct Plate {
  int width, height;
};

Plate plate_for(int code) {
  switch (code) {
    case 512:
      return {512, 512};
    case 2160:
      return {3840, 2160};
    case 4320:
      return {7680, 4320};
    default:
      return {1920, 1080};
  }
}

// The zig-zag ring and a key pose putting every vertex on the middle circle at frame 4.
Scene zigzag_scene(int n, Plate plate, CoordinateMethod method, Exterior exterior) {
  Scene scene;
  const double r = 0.4 * std::min(plate.width, plate.height);
  const Vec2 centre{plate.width / 2.0, plate.height / 2.0};
  Pose circle;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n, radius = r * (i % 2 == 0 ? 1.05 : 0.95);
    scene.cage.push_back(centre + Vec2{radius * std::cos(a), radius * std::sin(a)});
    circle.push_back(centre + Vec2{r * std::cos(a), r * std::sin(a)});
  }
  scene.coordinates.method = method;
  scene.coordinates.exterior = exterior;
  scene.sampling.filter = Filter::bilinear;
  Key rest, round;
  rest.frame = 1;
  round.frame = 4;
  round.pose.base = PoseSpec::Base::vertices;
  round.pose.vertices = circle;
  scene.timeline.keys = {rest, round};
  scene.timeline.frames = default_frames(scene.timeline.keys);
  return scene;
}

double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) * 1024.0;
}

void scale_case(benchmark::State& state, CoordinateMethod method, Exterior exterior) {
  const int n = int(state.range(0));
  const Plate plate = plate_for(int(state.range(1)));
  const Scene scene = zigzag_scene(n, plate, method, exterior);
  const Image source = gradient_image(plate.width, plate.height);
  double prepare_s = 0.0, frame_s = 0.0;
  std::size_t vertices = 0, triangles = 0, table = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<PreparedScene> maybe;
    try {
      maybe.emplace(prepare_scene(scene, source));
    } catch (const SceneError& e) {  // e.g. over the memory budget: the sweep records why
      state.SkipWithError(
          (e.diagnostics().empty() ? std::string("refused") : format_diagnostic(e.diagnostics()[0]))
              .c_str());
      break;
    }
    const PreparedScene& prepared = *maybe;
    const auto t1 = std::chrono::steady_clock::now();
    for (int frame = 1; frame <= 4; ++frame) {
      Image image = render_frame(prepared, frame);
      benchmark::DoNotOptimize(image.pixels().data());
    }
    const auto t2 = std::chrono::steady_clock::now();
    prepare_s = std::chrono::duration<double>(t1 - t0).count();
    frame_s = std::chrono::duration<double>(t2 - t1).count() / 4.0;
    vertices = prepared.mesh.vertices.size();
    triangles = prepared.mesh.triangles.size();
    table = prepared.table.bytes();
  }
  state.counters["prepare_s"] = prepare_s;
  state.counters["frame_s"] = frame_s;
  state.counters["mesh_vertices"] = double(vertices);
  state.counters["triangles"] = double(triangles);
  state.counters["table_bytes"] = double(table);
  state.counters["peak_rss_bytes"] = peak_rss_bytes();
}

void sweep(benchmark::internal::Benchmark* b) {
  for (int n : {16, 64, 256, 1024, 4096}) b->Args({n, 1080});
  for (int plate : {512, 2160, 4320}) b->Args({64, plate});
  b->Args({1024, 2160});  // the 4K target case
  b->ArgNames({"n", "plate"})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}

BENCHMARK_CAPTURE(scale_case, mean_value_clear, CoordinateMethod::mean_value, Exterior::clear)
    ->Apply(sweep);
BENCHMARK_CAPTURE(scale_case, mean_value_deform, CoordinateMethod::mean_value, Exterior::deform)
    ->Apply(sweep);
BENCHMARK_CAPTURE(scale_case, green, CoordinateMethod::green, Exterior::clear)->Apply(sweep);
BENCHMARK_CAPTURE(scale_case, harmonic, CoordinateMethod::harmonic, Exterior::clear)->Apply(sweep);

}  // namespace
}  // namespace morphox::bench
