// Pose evaluation per interpolation mode (issue 5 target: ≤ 1 ms per frame for a 100-vertex
// cage in every mode). The TimelineEvaluator is built once, as a render does; the setup cost
// (ARAP triangulation, factorisation, key parameters) is measured separately.

#include <benchmark/benchmark.h>

#include <cmath>

#include "morphox/scene.h"
#include "scene/timeline.h"

namespace morphox {
namespace {

// A 100-vertex star, keyed at four unevenly spaced frames: rest, turned by 150°, squashed and
// bent, turned back. Every key carries an easing and TCB parameters so all code paths run.
Scene hundred_vertex_scene(Interpolation mode) {
  constexpr double pi = 3.14159265358979323846;
  Scene scene;
  for (int k = 0; k < 100; ++k) {
    const double a = 2 * pi * k / 100, r = k % 2 ? 300.0 : 420.0;
    scene.cage.push_back({960 + r * std::cos(a), 540 + r * std::sin(a)});
  }
  auto key = [&](int frame, double degrees, double squash) {
    Key key;
    key.frame = frame;
    key.pose.base = PoseSpec::Base::vertices;
    const double t = degrees * pi / 180;
    for (std::size_t i = 0; i < scene.cage.size(); ++i) {
      const Vec2 d = scene.cage[i] - Vec2{960, 540};
      const Vec2 turned{std::cos(t) * d.x - std::sin(t) * d.y,
                        std::sin(t) * d.x + std::cos(t) * d.y};
      key.pose.vertices.push_back(Vec2{960 + turned.x, 540 + squash * turned.y} +
                                  Vec2{20 * std::sin(0.3 * i), 0});
    }
    key.ease.bezier = {0.42, 0.0, 0.58, 1.0};
    key.tcb = {0.2, -0.1, 0.3};
    return key;
  };
  scene.timeline.keys = {key(1, 0, 1), key(20, 150, 1), key(31, 200, 0.7), key(60, 40, 1.1)};
  scene.timeline.interpolation = mode;
  return scene;
}

void BM_PoseAt(benchmark::State& state) {
  const auto mode = Interpolation(state.range(0));
  const TimelineEvaluator timeline(hundred_vertex_scene(mode));
  double frame = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(timeline.pose_at(frame));
    frame += 0.37;  // every segment, never exactly on a key
    if (frame > 60.0) frame -= 59.0;
  }
}

void BM_TimelineSetup(benchmark::State& state) {
  const Scene scene = hundred_vertex_scene(Interpolation(state.range(0)));
  const std::vector<Pose> key_poses = resolve_key_poses(scene);
  for (auto _ : state) benchmark::DoNotOptimize(TimelineEvaluator(scene, key_poses));
}

void modes(benchmark::internal::Benchmark* b) {
  for (Interpolation m : {Interpolation::step, Interpolation::linear, Interpolation::catmull_rom,
                          Interpolation::tcb, Interpolation::arap}) {
    b->Arg(int(m));
  }
  b->ArgName("mode")->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_PoseAt)->Apply(modes);
BENCHMARK(BM_TimelineSetup)->Apply(modes);

}  // namespace
}  // namespace morphox
