#include "renderer/inspect/map_error.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "core/parallel.h"
#include "renderer/deform/deform_mesh.h"
#include "renderer/deform/green_map.h"
#include "renderer/inspect/exact_map.h"

namespace morphox {

MapError measure_map_error(const PreparedScene& prepared, const Pose& pose) {
  const RenderSettings& settings = prepared.settings;
  const bool green = settings.method == CoordinateMethod::green;
  if (settings.method != CoordinateMethod::mean_value && !green) {
    throw std::invalid_argument(
        "measure_map_error: only mean-value and green maps are evaluated exactly");
  }
  const RestMesh& mesh = prepared.mesh;
  const ExactMap exact_map(settings.coordinate_spec());
  std::vector<Vec2> deformed(mesh.vertices.size());
  deform_mesh_vertices(prepared.table, mesh, settings.rest_cage, pose, deformed);

  static constexpr double kBary[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                         {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                         {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                         {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  std::vector<double> errors(mesh.triangles.size() * 4, -1.0);
  const bool clear = settings.exterior == Exterior::clear;
  // Green: each triangle is compared with the exact map of its own branch (interior, or the
  // continuation through an open edge); undrawn triangles are skipped.
  const std::vector<int> branches =
      green ? green_triangle_branches(mesh, settings.rest_cage, settings.green_open_edges)
            : std::vector<int>{};
  parallel_for_blocks(0, mesh.triangles.size(), 256, [&](std::size_t begin, std::size_t end) {
    std::vector<double> scratch;
    for (std::size_t t = begin; t < end; ++t) {
      if (green ? branches[t] == kGreenNotDrawn : clear && !mesh.inside_cage[t]) continue;
      const auto& tri = mesh.triangles[t];
      for (int s = 0; s < 4; ++s) {
        Vec2 rest{0, 0}, interpolated{0, 0};
        for (int k = 0; k < 3; ++k) {
          rest += kBary[s][k] * mesh.vertices[tri[k]];
          interpolated += kBary[s][k] * deformed[tri[k]];
        }
        const std::optional<Vec2> exact =
            exact_map(rest, pose, scratch, green ? std::optional<int>(branches[t]) : std::nullopt);
        errors[t * 4 + s] = length(*exact - interpolated);
      }
    }
  });
  errors.erase(std::remove(errors.begin(), errors.end(), -1.0), errors.end());
  MapError result;
  result.samples = errors.size();
  if (errors.empty()) return result;
  std::sort(errors.begin(), errors.end());
  result.max_px = errors.back();
  result.median_px = errors[errors.size() / 2];
  result.p99_px = errors[std::min(errors.size() - 1, errors.size() * 99 / 100)];
  return result;
}

}  // namespace morphox
