#include "renderer/raster/rasterizer.h"

namespace morphox {

void rasterize_triangle(const SnappedTriangle& t, int width, int row_begin, int row_end,
                        std::span<std::int32_t> band_owners) {
  const std::int32_t key = t.key;
  std::int32_t* owners = band_owners.data();
  for_each_claimed_pixel(t, row_begin, row_end, [=](int col, int row) {
    claim_pixel(owners[std::size_t(row - row_begin) * width + col], key);
  });
}

void count_triangle_coverage(const SnappedTriangle& t, int width, int height,
                             std::span<std::int32_t> counts) {
  std::int32_t* pixels = counts.data();
  for_each_claimed_pixel(t, 0, height,
                         [=](int col, int row) { ++pixels[std::size_t(row) * width + col]; });
}

}  // namespace morphox
