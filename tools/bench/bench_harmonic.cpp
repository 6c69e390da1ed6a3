// Harmonic coordinates (issue 3): our FEM solve against
//   1. the 2009 study's own method (docs/math.md §2.2): a pixel mask and Jacobi sweeps
//      on a 300 × 457 image with a 29-vertex cage, 100 … 25,000 sweeps, timed and compared
//      with our converged solution;
//   2. CGAL 5.5's Harmonic_coordinates_2 + Delaunay_domain_2 on a 1920 × 1080 frame with a
//      64-vertex star cage, at equal accuracy (position error for a 100 px non-affine pose).
// Accuracy is measured after the timed loop and reported as counters.
// Run: build/tools/bench/morphox_bench --benchmark_filter=Harmonic

#include <benchmark/benchmark.h>

#include <CGAL/Barycentric_coordinates_2/Delaunay_domain_2.h>
#include <CGAL/Barycentric_coordinates_2/Harmonic_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/coordinates/harmonic.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/mesh/triangle_locator.h"
#include "renderer/render/prepare.h"
#include "scene/scene_defaults.h"
#include "tools/bench/bench_scenes.h"

namespace morphox::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// ---- Workloads ---------------------------------------------------------------------------

constexpr int kSeedWidth = 300, kSeedHeight = 457;

// A 29-vertex star-shaped, non-convex cage filling the seed's 300 × 457 "Sonic" image.
std::vector<Vec2> seed_cage() {
  std::vector<Vec2> cage;
  for (int k = 0; k < 29; ++k) {
    const double a = 2 * kPi * k / 29;
    const double f = 0.72 + 0.26 * std::sin(2.0 * k + 0.5 * std::sin(double(k)));
    cage.push_back({150 + 138 * f * std::cos(a), 228.5 + 220 * f * std::sin(a)});
  }
  return cage;
}

// Plain FEM mesh options: spacing, graded near cage vertices (reflex ones most, to the
// tolerance: see SizeField::kSingularScale).
MeshOptions fem_options(double spacing, double tolerance = MeshOptions{}.tolerance) {
  MeshOptions options;
  options.spacing = spacing;
  options.tolerance = tolerance;
  options.min_spacing = std::min(options.min_spacing, spacing / 4.0);
  options.grade_singular_vertices = true;
  return options;
}

// The renderer's own options for a harmonic scene (adds the coordinate-error refinement).
MeshOptions renderer_options(const std::vector<Vec2>& cage, double spacing, int width, int height) {
  Scene scene;
  scene.cage = cage;
  scene.coordinates.method = CoordinateMethod::harmonic;
  scene.coordinates.exterior = default_exterior(scene.coordinates.method);
  scene.coordinates.mesh.spacing = spacing;
  return mesh_options_for(scene, width, height);
}

struct Solved {
  RestMesh mesh;
  std::vector<double> h;  // node × n
};

Solved solve(const std::vector<Vec2>& cage, const MeshOptions& options) {
  Solved s;
  s.mesh = build_rest_mesh(cage, options);
  s.h = harmonic_coordinates(s.mesh, cage.size());
  return s;
}

// Evaluator for a solved mesh: point location + barycentric interpolation, zeros outside.
struct Field {
  explicit Field(Solved solved) : s(std::move(solved)), locator(s.mesh) {}
  void at(Vec2 p, std::size_t n, std::vector<double>& out) const {
    out.assign(n, 0.0);
    const TriangleLocation loc = locator.locate(p);
    if (loc.triangle < 0) return;
    const auto& tri = s.mesh.triangles[loc.triangle];
    for (int k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < n; ++i) out[i] += loc.barycentric[k] * s.h[tri[k] * n + i];
    }
  }
  Solved s;
  TriangleLocator locator;
};

std::vector<Vec2> interior_samples(const std::vector<Vec2>& cage, int count, std::uint64_t seed) {
  const auto [lo, hi] = bounding_box(cage);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
  std::vector<Vec2> points;
  while (int(points.size()) < count) {
    const Vec2 p{ux(rng), uy(rng)};
    if (point_in_polygon(cage, p)) points.push_back(p);
  }
  return points;
}

// Reference solutions: plain meshes with the spacing given and 1/16 of the default
// tolerance, so the graded sizes at reflex vertices are 4× finer too (a plain mesh with the
// default tolerance is no finer there than the mesh under test). Validated against
// independent, more strongly graded 1.5–2.7M-node solves (to 0.013 px at 1080p). Expensive:
// computed once per (cage, spacing) and kept.
const Field& reference_field(const std::string& name, const std::vector<Vec2>& cage,
                             double spacing) {
  static std::map<std::string, std::unique_ptr<Field>> cache;
  const std::string key = name + "@" + std::to_string(spacing);
  auto& slot = cache[key];
  if (!slot) {
    slot = std::make_unique<Field>(solve(cage, fem_options(spacing, MeshOptions{}.tolerance / 16)));
  }
  return *slot;
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, std::size_t(q * double(values.size())))];
}

// ---- 1. The seed's workload -------------------------------------------------------------

// Ours, converged: mesh + assembly + factorization + 29 solves. Accuracy: max coordinate error
// at 2000 random interior points against a solve with 16× finer spacing and 4× finer graded
// sizes (tolerance / 16): the 4× finer spacing alone was itself 1.9e-3 off.
void BM_HarmonicSeedWorkload(benchmark::State& state) {
  const std::vector<Vec2> cage = seed_cage();
  const double spacing = double(state.range(0));
  const bool renderer_mesh = state.range(1) != 0;
  const MeshOptions options = renderer_mesh
                                  ? renderer_options(cage, spacing, kSeedWidth, kSeedHeight)
                                  : fem_options(spacing);
  Solved last;
  double mesh_s = 0, solve_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    last.mesh = build_rest_mesh(cage, options);
    mesh_s = seconds_since(t0);
    const auto t1 = Clock::now();
    last.h = harmonic_coordinates(last.mesh, cage.size());
    solve_s = seconds_since(t1);
    benchmark::DoNotOptimize(last.h.data());
  }
  const Field ours(std::move(last));
  const Field& fine = reference_field("seed", cage, spacing / 16.0);
  const std::size_t n = cage.size();
  std::vector<double> a, b;
  double worst = 0.0;
  for (Vec2 p : interior_samples(cage, 2000, 3)) {
    ours.at(p, n, a);
    fine.at(p, n, b);
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  state.counters["nodes"] = double(ours.s.mesh.vertices.size());
  state.counters["mesh_s"] = mesh_s;
  state.counters["factor_solve_s"] = solve_s;
  state.counters["max_err_vs_fine"] = worst;
}
BENCHMARK(BM_HarmonicSeedWorkload)
    ->ArgNames({"spacing", "renderer_mesh"})
    ->Args({16, 0})
    ->Args({8, 0})
    ->Args({4, 0})
    ->Args({8, 1})
    ->Args({4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The seed's method, reimplemented faithfully in C++ (and parallel over the coordinates, so
// it uses both cores as ours does): label pixel centres INTERIOR (point in polygon) or
// BOUNDARY (within 0.5 px of an edge's line and closer than the edge length to both of its
// ends, the seed's rule, later edges overwriting earlier ones), set the boundary values to the
// hat functions (1 at the vertex, linear to 0 at its neighbours), start the interior at 0,
// and replace every interior value by the mean of its 4 neighbours, sweep after sweep (Jacobi).
struct SeedGrid {
  int width = kSeedWidth, height = kSeedHeight;
  std::vector<int> interior;              // pixel indices updated by the sweeps
  std::vector<std::vector<double>> init;  // per coordinate: initial grid (boundary values)
};

SeedGrid seed_mask(const std::vector<Vec2>& cage) {
  SeedGrid g;
  const std::size_t n = cage.size();
  const int w = g.width, h = g.height;
  enum Label : char { exterior, inside, boundary };
  std::vector<char> label(std::size_t(w) * h, exterior);
  g.init.assign(n, std::vector<double>(std::size_t(w) * h, 0.0));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Vec2 v{x + 0.5, y + 0.5};
      const std::size_t idx = std::size_t(y) * w + x;
      if (point_in_polygon(cage, v)) label[idx] = inside;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = cage[i], b = cage[(i + 1) % n];
        const double len = length(b - a);
        if (!(length(v - a) < len && length(v - b) < len)) continue;
        if (std::abs(cross(b - a, v - a)) / len > 0.5) continue;
        label[idx] = boundary;
        const double t = std::clamp(dot(v - a, b - a) / (len * len), 0.0, 1.0);
        for (std::size_t j = 0; j < n; ++j) g.init[j][idx] = 0.0;
        g.init[i][idx] = 1.0 - t;
        g.init[(i + 1) % n][idx] = t;
      }
    }
  }
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      if (label[std::size_t(y) * w + x] == inside) g.interior.push_back(y * w + x);
    }
  }
  return g;
}

void BM_HarmonicSeedJacobi(benchmark::State& state) {
  const std::vector<Vec2> cage = seed_cage();
  const std::size_t n = cage.size();
  const std::vector<int> checkpoints{100, 500, 2000, 5000, 25000};
  std::vector<double> checkpoint_s(checkpoints.size());
  std::vector<std::vector<double>> grids;
  SeedGrid g;
  double mask_s = 0;
  std::vector<std::vector<std::vector<double>>> snapshots(checkpoints.size());
  for (auto _ : state) {
    const auto t0 = Clock::now();
    g = seed_mask(cage);
    mask_s = seconds_since(t0);
    grids = g.init;
    std::vector<std::vector<double>> next = g.init;
    int done = 0;
    for (std::size_t c = 0; c < checkpoints.size(); ++c) {
      const int sweeps = checkpoints[c] - done;
      parallel_for(0, n, [&](std::size_t i) {
        std::vector<double>& cur = grids[i];
        std::vector<double>& nxt = next[i];
        const int w = g.width;
        for (int s = 0; s < sweeps; ++s) {
          for (int p : g.interior) {
            nxt[p] = 0.25 * (cur[p - 1] + cur[p + 1] + cur[p - w] + cur[p + w]);
          }
          for (int p : g.interior) cur[p] = nxt[p];
        }
      });
      done = checkpoints[c];
      checkpoint_s[c] = seconds_since(t0);
      state.PauseTiming();
      snapshots[c] = grids;
      state.ResumeTiming();
    }
  }
  // Error against our converged solution (FEM at 2 px spacing), at the interior pixel centres.
  const Field& converged = reference_field("seed", cage, 2.0);
  std::vector<double> exact;
  std::vector<std::vector<double>> exact_at(g.interior.size());
  std::vector<double> distance(g.interior.size());
  for (std::size_t k = 0; k < g.interior.size(); ++k) {
    const int p = g.interior[k];
    const Vec2 v{p % g.width + 0.5, p / g.width + 0.5};
    converged.at(v, n, exact_at[k]);
    double d = 1e300;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = cage[i], e = cage[(i + 1) % n] - a;
      const double t = std::clamp(dot(v - a, e) / dot(e, e), 0.0, 1.0);
      d = std::min(d, length(v - (a + t * e)));
    }
    distance[k] = d;
  }
  for (std::size_t c = 0; c < checkpoints.size(); ++c) {
    double worst = 0, worst_deep = 0, sq = 0;
    for (std::size_t k = 0; k < g.interior.size(); ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        const double e = std::abs(snapshots[c][i][g.interior[k]] - exact_at[k][i]);
        worst = std::max(worst, e);
        if (distance[k] > 3.0) worst_deep = std::max(worst_deep, e);
        sq += e * e;
      }
    }
    const std::string s = std::to_string(checkpoints[c]);
    state.counters["t_" + s] = checkpoint_s[c];
    state.counters["max_err_" + s] = worst;
    state.counters["max_err_3px_in_" + s] = worst_deep;
    state.counters["rms_err_" + s] = std::sqrt(sq / double(g.interior.size() * n));
  }
  state.counters["interior_px"] = double(g.interior.size());
  state.counters["mask_s"] = mask_s;
  state.counters["s_per_sweep"] = (checkpoint_s.back() - mask_s) / checkpoints.back();
}
BENCHMARK(BM_HarmonicSeedJacobi)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// ---- 2. 1080p, 64 vertices: ours against CGAL ---------------------------------------------

struct PositionError {
  double median = 0, p99 = 0, max = 0;
};

// |Σ_i (h_i − h_i^ref)(p) v'_i| at 2000 random interior points, for the 100 px pose.
template <typename Evaluate>
PositionError position_error(const std::vector<Vec2>& cage, Evaluate&& evaluate) {
  const Field& reference = reference_field("hd", cage, 2.0);
  const Pose pose = non_affine_pose(cage);
  const std::size_t n = cage.size();
  std::vector<double> a, b, errors;
  for (Vec2 p : interior_samples(cage, 2000, 5)) {
    evaluate(p, a);
    reference.at(p, n, b);
    Vec2 d{0, 0};
    for (std::size_t i = 0; i < n; ++i) d += (a[i] - b[i]) * pose[i];
    errors.push_back(length(d));
  }
  return {percentile(errors, 0.5), percentile(errors, 0.99), percentile(errors, 1.0)};
}

void report(benchmark::State& state, const PositionError& e) {
  state.counters["pos_err_median_px"] = e.median;
  state.counters["pos_err_p99_px"] = e.p99;
  state.counters["pos_err_max_px"] = e.max;
}

void BM_HarmonicHD64_Ours(benchmark::State& state) {
  const std::vector<Vec2> cage = full_hd_star(64);
  const double spacing = double(state.range(0));
  const bool renderer_mesh = state.range(1) != 0;
  const MeshOptions options =
      renderer_mesh ? renderer_options(cage, spacing, 1920, 1080) : fem_options(spacing);
  Solved last;
  double mesh_s = 0, factor_s = 0, solve_s = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    last.mesh = build_rest_mesh(cage, options);
    mesh_s = seconds_since(t0);
    const auto t1 = Clock::now();
    const HarmonicSolver solver(last.mesh, cage.size());
    factor_s = seconds_since(t1);
    const auto t2 = Clock::now();
    std::vector<double> identity(cage.size() * cage.size(), 0.0);
    for (std::size_t j = 0; j < cage.size(); ++j) identity[j * cage.size() + j] = 1.0;
    last.h = solver.solve(identity, cage.size());
    solve_s = seconds_since(t2);
    benchmark::DoNotOptimize(last.h.data());
  }
  const Field ours(std::move(last));
  report(state, position_error(
                    cage, [&](Vec2 p, std::vector<double>& out) { ours.at(p, cage.size(), out); }));
  state.counters["nodes"] = double(ours.s.mesh.vertices.size());
  state.counters["mesh_s"] = mesh_s;
  state.counters["setup_factor_s"] = factor_s;
  state.counters["solve_s"] = solve_s;
}
BENCHMARK(BM_HarmonicHD64_Ours)
    ->ArgNames({"spacing", "renderer_mesh"})
    ->Args({32, 0})
    ->Args({16, 0})
    ->Args({8, 0})
    ->Args({4, 0})
    ->Args({8, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalDomain = CGAL::Barycentric_coordinates::Delaunay_domain_2<std::vector<CgalPoint>, Kernel>;
using CgalHarmonic = CGAL::Barycentric_coordinates::Harmonic_coordinates_2<std::vector<CgalPoint>,
                                                                           CgalDomain, Kernel>;

// CGAL's own pipeline: Delaunay_domain_2::create(max_edge_length, seed) (Delaunay_mesher_2,
// shape bound 0.125), then Harmonic_coordinates_2 setup / factorize (SimplicialLDLT) / solve.
void BM_HarmonicHD64_CGAL(benchmark::State& state) {
  const std::vector<Vec2> cage = full_hd_star(64);
  std::vector<CgalPoint> polygon;
  for (Vec2 v : cage) polygon.emplace_back(v.x, v.y);
  const std::vector<CgalPoint> seeds{CgalPoint(960, 540)};
  const double max_edge = double(state.range(0));
  std::unique_ptr<CgalDomain> domain;
  std::unique_ptr<CgalHarmonic> hc;
  double mesh_s = 0, factor_s = 0, solve_s = 0;
  for (auto _ : state) {
    hc.reset();
    const auto t0 = Clock::now();
    domain = std::make_unique<CgalDomain>(polygon);
    domain->create(max_edge, seeds);
    mesh_s = seconds_since(t0);
    const auto t1 = Clock::now();
    hc = std::make_unique<CgalHarmonic>(polygon, *domain);
    hc->setup();
    hc->factorize();
    factor_s = seconds_since(t1);
    const auto t2 = Clock::now();
    hc->solve();
    solve_s = seconds_since(t2);
  }
  // Sanity of CGAL's evaluation (point location + its boundary data): partition of unity
  // and linear reproduction at the sample points. Both hold to round-off, so its larger
  // errors are discretization: this star's inner vertices are reflex at 297°–335°, where
  // the exact solution behaves like r^(π/θ) ≈ r^0.54 and CGAL's ungraded mesh (one
  // max_edge_length everywhere) is too coarse; the error also pollutes the rest of the domain.
  double pu = 0.0, reproduction = 0.0;
  report(state, position_error(cage, [&](Vec2 p, std::vector<double>& out) {
           out.clear();
           (*hc)(CgalPoint(p.x, p.y), std::back_inserter(out));
           if (out.size() != cage.size()) out.assign(cage.size(), 0.0);
           double sum = 0.0;
           Vec2 x{0.0, 0.0};
           for (std::size_t i = 0; i < cage.size(); ++i) {
             sum += out[i];
             x += out[i] * cage[i];
           }
           pu = std::max(pu, std::abs(sum - 1.0));
           reproduction = std::max(reproduction, length(x - p));
         }));
  state.counters["cgal_pu_err"] = pu;
  state.counters["cgal_linear_reproduction_px"] = reproduction;
  state.counters["nodes"] = double(domain->number_of_vertices());
  state.counters["mesh_s"] = mesh_s;
  state.counters["setup_factor_s"] = factor_s;
  state.counters["solve_s"] = solve_s;
}
BENCHMARK(BM_HarmonicHD64_CGAL)
    ->ArgName("max_edge")
    ->Arg(32)
    ->Arg(16)
    ->Arg(8)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace morphox::bench
