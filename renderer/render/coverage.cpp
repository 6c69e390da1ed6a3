#include "renderer/render/coverage.h"

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/render/mesh_passes.h"

namespace morphox {

std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Pose& pose) {
  const DeformedMesh deformed = deformed_mesh(prepared, pose);
  const int width = deformed.width, height = deformed.height;
  std::vector<std::int32_t> counts(std::size_t(width) * height, 0);
  for (const SnappedTriangle& s : deformed.snapped) {
    count_triangle_coverage(s, width, height, counts);
  }
  return counts;
}

std::vector<float> render_coverage(const PreparedScene& prepared, const Pose& pose) {
  const RenderSettings& settings = prepared.settings;
  const int width = settings.canvas_width, height = settings.canvas_height;
  std::vector<float> coverage(std::size_t(width) * height, 1.0f);
  if (settings.mapping == Mapping::forward) {
    // Pixel-centre coverage of the drawn triangles, then the exact area on boundary pixels.
    DeformedMesh deformed = deformed_mesh(prepared, pose);
    claim_owners(deformed);
    const auto bins = bin_segments(deformed.boundary, height, kBandRows);
    for_each_band(height, [&](std::size_t band, BandRows rows) {
      render_detail::band_coverage(deformed, bins[band], rows, coverage.data());
    });
    return coverage;
  }
  if (settings.exterior == Exterior::clear || settings.method == CoordinateMethod::harmonic) {
    // Inverse mapping draws the pose polygon's interior (all of the canvas with mean value and
    // exterior: deform).
    const Vec2 offset = settings.canvas_offset;
    parallel_for(0, std::size_t(height), [&](std::size_t row) {
      for (int col = 0; col < width; ++col) {
        const bool in = point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset);
        coverage[row * width + col] = in ? 1.0f : 0.0f;
      }
    });
    const std::vector<BoundarySegment> segments = polygon_segments(pose, offset);
    const auto bins = bin_segments(segments, height, kBandRows);
    for_each_band(height, [&](std::size_t band, BandRows rows) {
      render_detail::add_coverage_cells(segments, bins[band], width, rows, coverage.data());
    });
  }
  return coverage;
}

}  // namespace morphox
