// Tracing a cage from a large image (docs/performance.md, "Tracing" rows; docs/tracing.md,
// "Cost"). The inputs are generated here: an anti-aliased five-pointed star filling the image
// (one shape) and seven wobbly blobs apart from each other (bridged into one cage), at 4096²
// and 8192², traced with the default tolerance and with --vertices 16 and 256.
//
// BM_Trace: trace_cage of the alpha plane in this process (no file).
// BM_CageProcess: a whole `morphox cage FILE …` process on the image written as an 8-bit PNG
// (into $TMPDIR, kept there for the next run), its wall time and its peak RSS (from
// /usr/bin/time: the child's own high-water mark would include this process's, which the
// generated images make large), so that reading the file counts. MORPHOX_BENCH_CAGE_BINARY names
// another morphox to time instead (an older build, for a ratio in the same session); the default is
// ../morphox beside this benchmark. One iteration per repetition:
//   morphox_bench --benchmark_filter='BM_CageProcess/size:4096/' --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/polygon.h"
#include "morphox/trace.h"
#include "renderer/image/image_io.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

// Alpha from a signed distance (px, negative inside): a 1 px anti-aliased edge.
float coverage(double signed_distance) {
  return float(std::clamp(0.5 - signed_distance, 0.0, 1.0));
}

// The star of examples/01 scaled to the image: outer radius 0.39·size, inner 0.164·size.
AlphaPlane star_plane(int size) {
  const Vec2 c{size / 2.0, size / 2.0};
  std::vector<Vec2> star;
  for (int k = 0; k < 10; ++k) {
    const double a = -kPi / 2 + kPi * k / 5, r = size * (k % 2 ? 0.164 : 0.39);
    star.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  auto signed_distance = [&](Vec2 p) {
    double d = 1e300;
    for (std::size_t i = 0; i < star.size(); ++i) {
      d = std::min(d, distance_to_segment(p, star[i], star[(i + 1) % star.size()]));
    }
    return point_in_polygon(star, p) ? -d : d;
  };
  // By 16 × 16 blocks: the distance is 1-Lipschitz, so a block whose centre is more than
  // 8√2 + 1 px from the edge is wholly inside or outside; only the others need each pixel's.
  AlphaPlane plane{size, size, std::vector<float>(std::size_t(size) * size, 0.0f)};
  constexpr int kBlock = 16;
  for (int by = 0; by < size; by += kBlock) {
    for (int bx = 0; bx < size; bx += kBlock) {
      const double centre = signed_distance({bx + kBlock / 2.0, by + kBlock / 2.0});
      const bool uniform = std::abs(centre) > kBlock / 2.0 * std::sqrt(2.0) + 1.0;
      for (int y = by; y < std::min(size, by + kBlock); ++y) {
        for (int x = bx; x < std::min(size, bx + kBlock); ++x) {
          plane.alpha[std::size_t(y) * size + x] =
              uniform ? (centre < 0 ? 1.0f : 0.0f) : coverage(signed_distance({x + 0.5, y + 0.5}));
        }
      }
    }
  }
  return plane;
}

// Seven blobs r·(1 + 0.25 sin 5θ + 0.1 cos 3θ) of radii 0.05–0.14·size, well apart.
AlphaPlane shapes_plane(int size) {
  struct Blob {
    double x, y, r;
  };
  const Blob blobs[] = {{0.2, 0.2, 0.12},   {0.55, 0.18, 0.09}, {0.84, 0.26, 0.1},
                        {0.24, 0.62, 0.14}, {0.6, 0.55, 0.11},  {0.86, 0.78, 0.08},
                        {0.45, 0.88, 0.05}};
  AlphaPlane plane{size, size, std::vector<float>(std::size_t(size) * size, 0.0f)};
  for (const Blob& b : blobs) {
    const double cx = b.x * size, cy = b.y * size, r = b.r * size;
    const int x0 = std::max(0, int(cx - 1.4 * r)), x1 = std::min(size, int(cx + 1.4 * r));
    const int y0 = std::max(0, int(cy - 1.4 * r)), y1 = std::min(size, int(cy + 1.4 * r));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, t = std::atan2(dy, dx);
        const double edge = r * (1 + 0.25 * std::sin(5 * t) + 0.1 * std::cos(3 * t));
        float& a = plane.alpha[std::size_t(y) * size + x];
        a = std::max(a, coverage(std::hypot(dx, dy) - edge));
      }
    }
  }
  return plane;
}

const AlphaPlane& plane_for(int shape, int size) {
  static std::map<std::pair<int, int>, AlphaPlane> planes;
  auto it = planes.find({shape, size});
  if (it == planes.end()) {
    it = planes.emplace(std::pair(shape, size), shape == 0 ? star_plane(size) : shapes_plane(size))
             .first;
  }
  return it->second;
}

TraceOptions options_for(int vertices) {
  TraceOptions options;
  if (vertices > 0) options.vertices = vertices;
  return options;
}

void BM_Trace(benchmark::State& state) {
  const int size = int(state.range(0)), vertices = int(state.range(1));
  const AlphaPlane& plane = plane_for(int(state.range(2)), size);
  TracedCage cage;
  for (auto _ : state) {
    cage = trace_cage(plane, options_for(vertices));
    benchmark::DoNotOptimize(cage.vertices.data());
  }
  state.counters["vertices"] = double(cage.vertices.size());
  state.counters["tolerance_px"] = cage.tolerance;
  state.counters["shapes"] = cage.shapes;
}

// The image as an 8-bit PNG in the temp folder, written once per run of the benchmark.
std::string png_for(int shape, int size) {
  namespace fs = std::filesystem;
  const fs::path path =
      fs::temp_directory_path() /
      ("morphox-bench-trace-" + std::to_string(shape) + "-" + std::to_string(size) + ".png");
  if (!fs::exists(path)) {
    const AlphaPlane& plane = plane_for(shape, size);
    Image image(size, size);
    for (std::size_t i = 0; i < plane.alpha.size(); ++i) {
      const float a = plane.alpha[i];
      float* p = image.pixels().data() + 4 * i;
      p[0] = 0.8f * a, p[1] = 0.5f * a, p[2] = 0.2f * a, p[3] = a;
    }
    write_frame(path.string(), image, {});
  }
  return path.string();
}

std::string cage_binary() {
  if (const char* other = std::getenv("MORPHOX_BENCH_CAGE_BINARY"); other && *other) return other;
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "morphox")
      .string();
}

void BM_CageProcess(benchmark::State& state) {
  const int size = int(state.range(0)), vertices = int(state.range(1)), shape = int(state.range(2));
  const std::string image = png_for(shape, size);
  const std::string binary = cage_binary();
  const std::string out = image + ".cage.txt";
  const std::string rss_file = image + ".rss";
  std::vector<std::string> args{"/usr/bin/time", "-f",   "%M",  "-o", rss_file,
                                binary,          "cage", image, "-o", out};
  if (vertices > 0) args.insert(args.end(), {"--vertices", std::to_string(vertices)});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  double peak_mb = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
      state.SkipWithError("cannot run /usr/bin/time");
      break;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError(("morphox cage failed: " + binary).c_str());
      break;
    }
    std::ifstream rss(rss_file);
    double kb = 0.0;
    rss >> kb;
    peak_mb = std::max(peak_mb, kb / 1024.0);
  }
  state.counters["peak_rss_mb"] = peak_mb;
}

void cases(benchmark::internal::Benchmark* b) {
  for (int shape : {0, 1}) {
    for (int size : {4096, 8192}) {
      for (int vertices : {0, 16, 256}) b->Args({size, vertices, shape});
    }
  }
  b->ArgNames({"size", "vertices", "shape"})->Unit(benchmark::kSecond)->Iterations(1);
}

BENCHMARK(BM_Trace)->Apply(cases)->UseRealTime();
BENCHMARK(BM_CageProcess)->Apply(cases)->UseManualTime();

}  // namespace
}  // namespace morphox::bench
