#include "renderer/raster/mesh_snapping.h"

#include <algorithm>

#include "core/parallel.h"

namespace morphox {

namespace {

// Triangles per parallel block: fixed, so that block boundaries (and with them the order of
// everything assembled from blocks) do not depend on the thread count.
constexpr std::size_t kBlock = 8192;

std::size_t block_count(std::size_t items) {
  return (items + kBlock - 1) / kBlock;
}

}  // namespace

SnappedTriangles snap_drawn_triangles(const RestMesh& mesh, bool draw_exterior,
                                      const std::vector<Vec2>& canvas_vertices, int width,
                                      int height, const std::vector<bool>& drawn) {
  // Each vertex is snapped once, not once per triangle (about six share it).
  std::vector<SnappedPoint, detail::DefaultInitAllocator<SnappedPoint>> points(canvas_vertices.size());
  parallel_for_blocks(0, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) points[v] = snap_point(canvas_vertices[v]);
  });
  const auto& triangles = mesh.triangles;
  SnappedTriangles all(triangles.size());  // not cleared: every slot is written
  parallel_for_blocks(0, triangles.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      SnappedTriangle& slot = all[t];
      const auto& tri = triangles[t];
      const bool wanted = drawn.empty() ? draw_exterior || mesh.inside_cage[t] : bool(drawn[t]);
      if (!wanted || !snap_triangle_from_points(points[tri[0]], points[tri[1]], points[tri[2]],
                                                std::int32_t(t), width, height, slot)) {
        slot = SnappedTriangle::empty_slot(std::int32_t(t));
      }
    }
  });
  return all;
}

TriangleBands bin_triangles_by_band(std::span<const SnappedTriangle> snapped, int height,
                                    int band_rows) {
  const std::size_t bands = std::size_t(std::max((height + band_rows - 1) / band_rows, 0));
  const std::size_t blocks = block_count(snapped.size());
  // Rows of drawn triangles are ≥ 0; for the usual power-of-two band height the band is a
  // shift (two integer divisions per triangle and pass were a third of the binning).
  const bool power_of_two = band_rows > 0 && (band_rows & (band_rows - 1)) == 0;
  const int shift = power_of_two ? __builtin_ctz(unsigned(band_rows)) : 0;
  auto band_of = [=](int row) { return power_of_two ? row >> shift : row / band_rows; };
  // visit(i, b) for every non-empty triangle i of `block` and every band b its rows reach.
  auto for_each_band_of_block = [&](std::size_t block, auto visit) {
    const std::size_t end = std::min(snapped.size(), (block + 1) * kBlock);
    for (std::size_t i = block * kBlock; i < end; ++i) {
      const SnappedTriangle& t = snapped[i];
      if (t.empty()) continue;
      const int last = band_of(t.row_end - 1);
      for (int b = band_of(t.row_begin); b <= last; ++b) visit(i, b);
    }
  };
  // Counting sort by band: count per (block, band), then each block writes its indices at
  // the offsets the counts give, so every band lists its triangles in increasing order.
  std::vector<std::size_t> count(blocks * bands, 0);
  parallel_for(0, blocks, [&](std::size_t block) {
    std::size_t* own = count.data() + block * bands;
    for_each_band_of_block(block, [own](std::size_t, int b) { ++own[b]; });
  });
  TriangleBands out;
  out.start.assign(bands + 1, 0);
  std::vector<std::size_t> cursor(blocks * bands);
  std::size_t total = 0;
  for (std::size_t b = 0; b < bands; ++b) {
    out.start[b] = total;
    for (std::size_t block = 0; block < blocks; ++block) {
      cursor[block * bands + b] = total;
      total += count[block * bands + b];
    }
  }
  out.start[bands] = total;
  out.items.resize(total);
  parallel_for(0, blocks, [&](std::size_t block) {
    std::size_t* at = cursor.data() + block * bands;
    for_each_band_of_block(block,
                           [&](std::size_t i, int b) { out.items[at[b]++] = std::uint32_t(i); });
  });
  return out;
}

}  // namespace morphox
