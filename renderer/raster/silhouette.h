#pragma once
/// Antialiased silhouettes: the boundary of the drawn part of a mesh (the edges of drawn
/// triangles that no other drawn triangle shares), its exact per-pixel coverage
/// (raster/coverage_cells.h), and the optional feather (`sampling.feather`).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/raster/coverage_cells.h"

namespace morphox {

/// An edge of the drawn region: local edge `edge` (vertices k → k + 1) of triangle `triangle`.
struct MeshBoundaryEdge {
  std::int32_t triangle = 0;
  std::int8_t edge = 0;
};

/// The boundary edges of the triangles with drawn[t] (all triangles when `drawn` is empty), in
/// triangle order: edges whose vertex pair no other drawn triangle has.
std::vector<MeshBoundaryEdge> mesh_boundary_edges(std::span<const std::array<int, 3>> triangles,
                                                  const std::vector<bool>& drawn);

/// The boundary edges placed at `canvas_vertices`, each directed as it runs in its triangle and
/// keyed by its triangle index.
std::vector<BoundarySegment> boundary_segments(std::span<const std::array<int, 3>> triangles,
                                               std::span<const MeshBoundaryEdge> edges,
                                               std::span<const Vec2> canvas_vertices);

/// The closed polygon `pose` (canvas pixel space) as segments, all with key 0.
std::vector<BoundarySegment> polygon_segments(std::span<const Vec2> polygon, Vec2 offset);

/// Per band of `band_rows` rows of a height-row canvas, the indices of the segments that cross
/// its rows (y range overlapping the band, grown by `margin` pixels).
std::vector<std::vector<std::uint32_t>> bin_segments(std::span<const BoundarySegment> segments,
                                                     int height, int band_rows,
                                                     double margin = 0.0);

/// Feather weight for `feather` > 0 pixels: smoothstep(0, feather, d) = t²(3 − 2t),
/// t = clamp(d / feather, 0, 1), where d is the distance from the pixel centre to the nearest
/// boundary segment. Computes d for rows [row_begin, row_end) into `distance` (width per row;
/// pixels farther than `feather` keep the value `feather`).
void boundary_distances(std::span<const BoundarySegment> segments,
                        std::span<const std::uint32_t> indices, int width, int row_begin,
                        int row_end, double feather, std::span<float> distance);

inline float feather_weight(float distance, double feather) {
  const float t = std::min(1.0f, std::max(0.0f, float(distance / feather)));
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace morphox
