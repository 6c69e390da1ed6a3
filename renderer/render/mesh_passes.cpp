#include "renderer/render/mesh_passes.h"

#include "renderer/raster/rasterizer.h"
#include "renderer/render/triangle_passes.h"

namespace morphox::render_detail {

void add_coverage_cells(std::span<const BoundarySegment> segments,
                        std::span<const std::uint32_t> band_segments, int width, BandRows rows,
                        float* coverage) {
  for (const CoverageCell& cell :
       coverage_cells(segments, band_segments, width, rows.row0, rows.row1)) {
    coverage[std::size_t(cell.row) * width + cell.col] = cell.coverage;
  }
}

void band_coverage(const DeformedMesh& deformed, std::span<const std::uint32_t> band_segments,
                   BandRows rows, float* coverage) {
  const std::size_t begin = std::size_t(rows.row0) * deformed.width;
  const std::size_t end = std::size_t(rows.row1) * deformed.width;
  const std::int32_t* const owners = deformed.owners.data();
  for (std::size_t i = begin; i < end; ++i) coverage[i] = owners[i] != kNoOwner ? 1.0f : 0.0f;
  add_coverage_cells(deformed.boundary, band_segments, deformed.width, rows, coverage);
}

void write_band_coverage(const MeshPassTargets& targets, const DeformedMesh& deformed,
                         std::size_t band, BandRows rows) {
  if (targets.coverage) {
    band_coverage(deformed, targets.coverage_segments[band], rows, targets.coverage);
  }
}

void draw_mesh_passes(DeformedMesh& deformed, std::span<const Vec2> source_vertices,
                      const MeshPassTargets& targets) {
  const int width = deformed.width;
  deformed.start_claiming();
  for_each_band(
      deformed.height,
      [&](std::size_t band, BandRows rows) {
        std::int32_t* const owners = deformed.unclaim_rows(rows);
        with_pass_set(targets, [&](auto st, auto motion) {
          for (std::uint32_t i : deformed.bands.band(band)) {
            const SnappedTriangle& triangle = deformed.snapped[i];
            const std::int32_t key = triangle.key;
            const TrianglePasses<decltype(st)::value, decltype(motion)::value> passes(
                targets, deformed, source_vertices, key);
            for_each_claimed_span(
                triangle, rows.row0, rows.row1, [&](int row, int first, int last) {
                  std::int32_t* const line = owners + std::size_t(row - rows.row0) * width;
                  for (int col = first; col < last; ++col) {
                    if (claim_pixel(line[col], key)) passes.write(col, row);
                  }
                });
          }
        });
        const std::size_t first = std::size_t(rows.row0) * width;
        for_each_unowned(deformed, rows, [&](std::size_t i) { targets.clear(first + i); });
        write_band_coverage(targets, deformed, band, rows);
      },
      deformed.cancel);
}

}  // namespace morphox::render_detail
