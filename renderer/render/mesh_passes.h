#pragma once
// Internal to renderer/render: the data passes (frame_passes.h) written by the drawing of the
// deformed mesh that finds its owners, band by band: st and motion at each pixel a triangle
// claims, in the loop that claims it (triangle_passes.h; the RGBA's loop, band_drawing.h, or
// without RGBA draw_mesh_passes); the rest (unowned pixels, coverage) once the band's owners are
// known.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/raster/coverage_cells.h"
#include "renderer/raster/mesh_snapping.h"
#include "renderer/render/deformed_mesh.h"

namespace morphox::render_detail {

// Where a drawing writes the data passes: st and motion 2 floats per canvas pixel, coverage
// 1, row-major; null when the pass is not wanted.
struct MeshPassTargets {
  float* st = nullptr;
  float* motion = nullptr;
  float* coverage = nullptr;
  std::span<const Vec2> next;  // the canvas vertices at frame + 1 (motion)
  double inv_width = 0.0;      // 1 / the source's width and height (st)
  double inv_height = 0.0;
  // Per band, the boundary segments crossing it (bin_segments of DeformedMesh::boundary, no
  // margin; coverage).
  std::vector<std::vector<std::uint32_t>> coverage_segments;

  // (0, 0) st and motion at canvas pixel `pixel`, which no triangle owns.
  void clear(std::size_t pixel) const {
    for (float* plane : {st, motion}) {
      if (plane) plane[2 * pixel] = plane[2 * pixel + 1] = 0.0f;
    }
  }
};

// Sets the pixels of `rows` that `segments` (those listed in `band_segments`, all that cross
// the rows) touch to the exact fraction of them inside the region they bound; `coverage` is
// the canvas plane (width values per row).
void add_coverage_cells(std::span<const BoundarySegment> segments,
                        std::span<const std::uint32_t> band_segments, int width, BandRows rows,
                        float* coverage);

// The coverage pass of `rows` of `deformed`, whose owners are found there: 1 at the pixel
// centres a triangle owns, 0 at the others, then the boundary's cells (`band_segments`).
void band_coverage(const DeformedMesh& deformed, std::span<const std::uint32_t> band_segments,
                   BandRows rows, float* coverage);

// The coverage pass of band `band` (if wanted), once the drawing has found its owners there.
void write_band_coverage(const MeshPassTargets& targets, const DeformedMesh& deformed,
                         std::size_t band, BandRows rows);

// The passes without the RGBA: finds the owners of `deformed` and writes `targets`, with st
// taken through the maps onto `source_vertices`.
void draw_mesh_passes(DeformedMesh& deformed, std::span<const Vec2> source_vertices,
                      const MeshPassTargets& targets);

}  // namespace morphox::render_detail
