#include "tools/fuzz/fuzz_inputs.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "scene/scene_io.h"

namespace morphox::fuzz {
namespace {

constexpr const char* kHead = R"(morphox: 1
image: source.png
cage: [[4, 3], [34, 5], [31, 26], [6, 28]]
)";

constexpr const char* kKeys = R"(timeline:
  frames: 1-3
  keys:
    - {frame: 1, pose: rest}
    - {frame: 2, pose: [[4, 3], [36, 7], [29, 25], [6, 28]]}
    - {frame: 3, pose: {from: rest, translate: [2, 1]}}
)";

Scene load(const std::string& text) {
  SceneLoadResult r = load_scene_string(text, "fuzz.yaml", ".");
  if (!r.ok()) throw std::logic_error("fuzz_inputs: a cache scene does not load:\n" + text);
  return std::move(r.scene);
}

}  // namespace

std::vector<Scene> coordinate_cache_scenes() {
  // Coarse meshes of a convex cage (no reflex corner to grade towards), so that entries stay
  // within some 30 KB.
  const std::string head = kHead, keys = kKeys;
  const std::string mesh = "mesh: {spacing: 12, map_tolerance: 2, tolerance: 0.2}";
  return {
      load(head + "coordinates: {" + mesh + "}\n" + keys),
      load(head + "coordinates: {exterior: clear, " + mesh + "}\n" + keys +
           "  interpolation: arap\n"),
      load(head + "coordinates: {method: green, exterior: clear, green: {open_edges: [1]}, " +
           mesh + "}\n" + keys),
      load(head + "coordinates: {method: harmonic, exterior: clear, " + mesh + "}\n" + keys),
  };
}

std::vector<RenderPlan> coordinate_cache_plans() {
  std::vector<RenderPlan> plans;
  for (const Scene& scene : coordinate_cache_scenes()) {
    plans.push_back(plan_render(scene, kCacheSource, 0));
  }
  return plans;
}

AlphaPlane trace_cache_alpha() {
  AlphaPlane plane{24, 20, std::vector<float>(24 * 20, 0.0f)};
  for (int y = 0; y < plane.height; ++y) {
    for (int x = 0; x < plane.width; ++x) {
      const bool first = std::hypot(x - 7.0, y - 9.0) < 5.0;
      const bool second = std::hypot(x - 17.5, y - 11.0) < 3.5;
      if (first || second) plane.alpha[std::size_t(y * plane.width + x)] = 1.0f;
    }
  }
  return plane;
}

std::vector<TraceOptions> trace_cache_options() {
  TraceOptions by_tolerance;
  by_tolerance.margin = 2.0;
  TraceOptions by_count = by_tolerance;
  by_count.vertices = 8;
  TraceOptions largest = by_tolerance;
  largest.largest = true;
  largest.tolerance = 0.5;
  return {by_tolerance, by_count, largest};
}

}  // namespace morphox::fuzz
