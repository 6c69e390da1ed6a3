#include "renderer/render/mesh_snapping.h"

#include <algorithm>

#include "renderer/render/parallel.h"

namespace morphox {

Affine source_from_canvas(Vec2 y0, Vec2 y1, Vec2 y2, Vec2 x0, Vec2 x1, Vec2 x2) {
  const Vec2 dy1 = y1 - y0, dy2 = y2 - y0, dx1 = x1 - x0, dx2 = x2 - x0;
  const double det = cross(dy1, dy2);
  Affine m;
  if (det == 0.0) return m;
  // M = X · Y⁻¹ with Y⁻¹ = [[dy2.y, −dy2.x], [−dy1.y, dy1.x]] / det.
  m.a = (dx1.x * dy2.y - dx2.x * dy1.y) / det;
  m.b = (dx2.x * dy1.x - dx1.x * dy2.x) / det;
  m.d = (dx1.y * dy2.y - dx2.y * dy1.y) / det;
  m.e = (dx2.y * dy1.x - dx1.y * dy2.x) / det;
  m.c = x0.x - (m.a * y0.x + m.b * y0.y);
  m.f = x0.y - (m.d * y0.x + m.e * y0.y);
  return m;
}

std::vector<SnappedTriangle> snap_drawn_triangles(const RestMesh& mesh, bool draw_exterior,
                                                  const std::vector<Vec2>& canvas_vertices,
                                                  int width, int height,
                                                  const std::vector<bool>& drawn) {
  const auto& triangles = mesh.triangles;
  // Snap fixed blocks in parallel, then concatenate them in block order, so the result is
  // the same for any thread count.
  constexpr std::size_t kBlock = 8192;
  std::vector<std::vector<SnappedTriangle>> blocks((triangles.size() + kBlock - 1) / kBlock);
  parallel_for(0, blocks.size(), [&](std::size_t block) {
    const std::size_t begin = block * kBlock, end = std::min(triangles.size(), begin + kBlock);
    std::vector<SnappedTriangle>& kept = blocks[block];
    kept.reserve(end - begin);
    SnappedTriangle snapped;
    for (std::size_t t = begin; t < end; ++t) {
      if (drawn.empty() ? !draw_exterior && !mesh.inside_cage[t] : !drawn[t]) continue;
      const auto& tri = triangles[t];
      if (snap_triangle(canvas_vertices[tri[0]], canvas_vertices[tri[1]], canvas_vertices[tri[2]],
                        std::int32_t(t), width, height, snapped)) {
        kept.push_back(snapped);
      }
    }
  });
  std::size_t count = 0;
  for (const auto& block : blocks) count += block.size();
  std::vector<SnappedTriangle> all;
  all.reserve(count);
  for (const auto& block : blocks) all.insert(all.end(), block.begin(), block.end());
  return all;
}

std::vector<std::vector<std::uint32_t>> bin_triangles_by_band(
    const std::vector<SnappedTriangle>& snapped, int height, int band_rows) {
  const int bands = (height + band_rows - 1) / band_rows;
  std::vector<std::vector<std::uint32_t>> band_triangles(std::max(bands, 0));
  for (std::size_t i = 0; i < snapped.size(); ++i) {
    for (int b = snapped[i].row_begin / band_rows; b <= (snapped[i].row_end - 1) / band_rows; ++b) {
      band_triangles[b].push_back(std::uint32_t(i));
    }
  }
  return band_triangles;
}

}  // namespace morphox
