#include "renderer/render/coverage.h"

#include <algorithm>

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/render/render_internal.h"
#include "renderer/render/render_pose.h"

namespace morphox {
namespace {

// coverage_counts for the mesh deformed to `canvas_vertices`.
std::vector<std::int32_t> count_coverage(const PreparedScene& prepared,
                                         const std::vector<Vec2>& canvas_vertices) {
  const int width = prepared.settings.canvas_width, height = prepared.settings.canvas_height;
  std::vector<std::int32_t> counts(std::size_t(width) * height, 0);
  for (const SnappedTriangle& s :
       snap_drawn_triangles(prepared.mesh, prepared.settings.exterior == Exterior::deform,
                            canvas_vertices, width, height, prepared.drawn_triangles)) {
    count_triangle_coverage(s, width, height, counts);
  }
  return counts;
}

}  // namespace

std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Pose& pose) {
  return count_coverage(prepared, deformed_canvas_vertices(prepared, pose));
}

std::vector<float> render_coverage(const PreparedScene& prepared, const Pose& pose) {
  const RenderSettings& settings = prepared.settings;
  const int width = settings.canvas_width, height = settings.canvas_height;
  std::vector<float> coverage(std::size_t(width) * height, 1.0f);
  std::vector<BoundarySegment> segments;
  if (settings.mapping == Mapping::forward) {
    // Pixel-centre coverage of the drawn triangles, then the exact area on boundary pixels.
    const std::vector<Vec2> canvas_vertices = deformed_canvas_vertices(prepared, pose);
    const std::vector<std::int32_t> counts = count_coverage(prepared, canvas_vertices);
    for (std::size_t i = 0; i < counts.size(); ++i) coverage[i] = counts[i] > 0 ? 1.0f : 0.0f;
    segments = boundary_segments(prepared.mesh.triangles, prepared.boundary_edges, canvas_vertices);
  } else if (settings.exterior == Exterior::clear ||
             settings.method == CoordinateMethod::harmonic) {
    // Inverse mapping draws the pose polygon's interior (all of the canvas with mean value and
    // exterior: deform).
    const Vec2 offset = settings.canvas_offset;
    parallel_for(0, std::size_t(height), [&](std::size_t row) {
      for (int col = 0; col < width; ++col) {
        const bool in = point_in_polygon(pose, Vec2{col + 0.5, row + 0.5} - offset);
        coverage[row * width + col] = in ? 1.0f : 0.0f;
      }
    });
    segments = polygon_segments(pose, offset);
  }
  const std::vector<std::vector<std::uint32_t>> bins = bin_segments(segments, height, kBandRows);
  parallel_for(0, bins.size(), [&](std::size_t band) {
    const int row0 = int(band) * kBandRows, row1 = std::min(height, row0 + kBandRows);
    for (const CoverageCell& cell : coverage_cells(segments, bins[band], width, row0, row1)) {
      coverage[std::size_t(cell.row) * width + cell.col] = cell.coverage;
    }
  });
  return coverage;
}

}  // namespace morphox
