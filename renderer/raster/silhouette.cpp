#include "renderer/raster/silhouette.h"

#include <algorithm>
#include <cmath>

namespace morphox {

std::vector<MeshBoundaryEdge> mesh_boundary_edges(std::span<const std::array<int, 3>> triangles,
                                                  const std::vector<bool>& drawn) {
  // Every drawn half-edge keyed by its unordered vertex pair; pairs seen once are boundary.
  struct HalfEdge {
    std::int64_t pair;
    std::int32_t triangle;
    std::int8_t edge;
  };
  std::vector<HalfEdge> half;
  half.reserve(triangles.size() * 3);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!drawn.empty() && !drawn[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      half.push_back({std::min(a, b) << 32 | std::max(a, b), std::int32_t(t), std::int8_t(k)});
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.pair != y.pair ? x.pair < y.pair : x.triangle < y.triangle;
  });
  std::vector<MeshBoundaryEdge> edges;
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i + 1;
    while (j < half.size() && half[j].pair == half[i].pair) ++j;
    if (j - i == 1) edges.push_back({half[i].triangle, half[i].edge});
    i = j;
  }
  std::sort(edges.begin(), edges.end(), [](const MeshBoundaryEdge& x, const MeshBoundaryEdge& y) {
    return x.triangle != y.triangle ? x.triangle < y.triangle : x.edge < y.edge;
  });
  return edges;
}

std::vector<BoundarySegment> boundary_segments(std::span<const std::array<int, 3>> triangles,
                                               std::span<const MeshBoundaryEdge> edges,
                                               std::span<const Vec2> canvas_vertices) {
  std::vector<BoundarySegment> segments(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto& tri = triangles[std::size_t(edges[i].triangle)];
    segments[i] = {canvas_vertices[std::size_t(tri[edges[i].edge])],
                   canvas_vertices[std::size_t(tri[(edges[i].edge + 1) % 3])], edges[i].triangle};
  }
  return segments;
}

std::vector<BoundarySegment> polygon_segments(std::span<const Vec2> polygon, Vec2 offset) {
  std::vector<BoundarySegment> segments(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    segments[i] = {polygon[i] + offset, polygon[(i + 1) % polygon.size()] + offset, 0};
  }
  return segments;
}

std::vector<std::vector<std::uint32_t>> bin_segments(std::span<const BoundarySegment> segments,
                                                     int height, int band_rows, double margin) {
  const int bands = (height + band_rows - 1) / band_rows;
  std::vector<std::vector<std::uint32_t>> bins(std::size_t(std::max(bands, 0)));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const double lo = std::min(segments[i].from.y, segments[i].to.y) - margin;
    const double hi = std::max(segments[i].from.y, segments[i].to.y) + margin;
    if (!(hi >= 0.0 && lo <= double(height))) continue;  // also drops NaN
    const int b0 = std::max(0, int(std::floor(lo)) / band_rows);
    const int b1 = std::min(bands - 1, int(std::floor(std::min(hi, double(height)))) / band_rows);
    for (int b = b0; b <= b1; ++b) bins[std::size_t(b)].push_back(std::uint32_t(i));
  }
  return bins;
}

void boundary_distances(std::span<const BoundarySegment> segments,
                        std::span<const std::uint32_t> indices, int width, int row_begin,
                        int row_end, double feather, std::span<float> distance) {
  std::fill(distance.begin(), distance.end(), float(feather));
  for (std::uint32_t i : indices) {
    const Vec2 a = segments[i].from, d = segments[i].to - segments[i].from;
    const double len2 = d.x * d.x + d.y * d.y;
    const int c0 = std::max(0, int(std::floor(std::min(a.x, a.x + d.x) - feather)));
    const int c1 = std::min(width - 1, int(std::ceil(std::max(a.x, a.x + d.x) + feather)));
    const int r0 = std::max(row_begin, int(std::floor(std::min(a.y, a.y + d.y) - feather)));
    const int r1 = std::min(row_end - 1, int(std::ceil(std::max(a.y, a.y + d.y) + feather)));
    for (int row = r0; row <= r1; ++row) {
      float* line = distance.data() + std::size_t(row - row_begin) * width;
      for (int col = c0; col <= c1; ++col) {
        const Vec2 p = Vec2{col + 0.5, row + 0.5} - a;
        const double t = len2 > 0.0 ? std::clamp((p.x * d.x + p.y * d.y) / len2, 0.0, 1.0) : 0.0;
        const double ex = p.x - t * d.x, ey = p.y - t * d.y;
        const float dist = float(std::sqrt(ex * ex + ey * ey));
        if (dist < line[col]) line[col] = dist;
      }
    }
  }
}

}  // namespace morphox
