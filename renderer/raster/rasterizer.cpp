#include "renderer/raster/rasterizer.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

constexpr double kMaxCoordinate = double(1 << 21);

// Smallest pixel index whose centre (i + 0.5) · kSubpixel is ≥ v (fixed point).
int first_centre_at_or_after(std::int64_t v) {
  // centre(i) = i·S + S/2 ≥ v  ⇔  i ≥ (v − S/2) / S
  const std::int64_t num = v - kSubpixel / 2;
  std::int64_t q = num / kSubpixel;
  if (q * kSubpixel < num) ++q;  // ceil for positive remainders
  return int(q);
}

// One past the largest pixel index whose centre is ≤ v.
int last_centre_before_or_at(std::int64_t v) {
  const std::int64_t num = v - kSubpixel / 2;
  std::int64_t q = num / kSubpixel;
  if (q * kSubpixel > num) --q;  // floor for negative values
  return int(q) + 1;
}

}  // namespace

bool snap_triangle(Vec2 a, Vec2 b, Vec2 c, std::int32_t index, int width, int height,
                   SnappedTriangle& out) {
  const Vec2 p[3] = {a, b, c};
  std::int64_t x[3], y[3];
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(p[k].x) < kMaxCoordinate && std::abs(p[k].y) < kMaxCoordinate)) return false;
    // Round half away from zero, as llround does, without the library call.
    const double sx = p[k].x * double(kSubpixel), sy = p[k].y * double(kSubpixel);
    x[k] = std::int64_t(sx + (sx >= 0.0 ? 0.5 : -0.5));
    y[k] = std::int64_t(sy + (sy >= 0.0 ? 0.5 : -0.5));
    out.x[k] = std::int32_t(x[k]);
    out.y[k] = std::int32_t(y[k]);
  }
  const std::int64_t area2 = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
  if (area2 == 0) return false;
  out.key = index | (area2 < 0 ? kBackFacingBit : 0);
  const auto [xmin, xmax] = std::minmax({x[0], x[1], x[2]});
  const auto [ymin, ymax] = std::minmax({y[0], y[1], y[2]});
  out.col_begin = std::max(0, first_centre_at_or_after(xmin));
  out.col_end = std::min(width, last_centre_before_or_at(xmax));
  out.row_begin = std::max(0, first_centre_at_or_after(ymin));
  out.row_end = std::min(height, last_centre_before_or_at(ymax));
  return out.col_begin < out.col_end && out.row_begin < out.row_end;
}

void rasterize_triangle(const SnappedTriangle& t, int width, int row_begin, int row_end,
                        std::span<std::int32_t> band_owners) {
  const std::int32_t key = t.key;
  std::int32_t* owners = band_owners.data();
  for_each_claimed_pixel(t, row_begin, row_end, [=](int col, int row) {
    std::int32_t& owner = owners[std::size_t(row - row_begin) * width + col];
    if (key < owner) owner = key;
  });
}

void count_triangle_coverage(const SnappedTriangle& t, int width, int height,
                             std::span<std::int32_t> counts) {
  std::int32_t* pixels = counts.data();
  for_each_claimed_pixel(t, 0, height,
                         [=](int col, int row) { ++pixels[std::size_t(row) * width + col]; });
}

}  // namespace morphox
