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

namespace raster_detail {

Edge make_edge(std::int64_t ux, std::int64_t uy, std::int64_t vx, std::int64_t vy, std::int64_t wx,
               std::int64_t wy) {
  // Canonical order: by y, then x.
  if (vy < uy || (vy == uy && vx < ux)) {
    std::swap(ux, vx);
    std::swap(uy, vy);
  }
  const std::int64_t dx = vx - ux, dy = vy - uy;
  // E(P) = dx·(P.y − u.y) − dy·(P.x − u.x)
  Edge e{-dy, dx, dy * ux - dx * uy};
  const std::int64_t ew = e.a * wx + e.b * wy + e.c;
  const int side = ew > 0 ? 1 : -1;
  // Top-left rule: a horizontal edge belongs to the triangle below it (side +1), any other
  // edge to the triangle on its right (side −1).
  const bool claims_ties = (dy == 0) ? side > 0 : side < 0;
  if (side < 0) {
    e.a = -e.a;
    e.b = -e.b;
    e.c = -e.c;
  }
  if (!claims_ties) e.c -= 1;  // E is an integer: E > 0 ⇔ E − 1 ≥ 0
  return e;
}

}  // namespace raster_detail

bool snap_triangle(Vec2 a, Vec2 b, Vec2 c, std::int32_t index, int width, int height,
                   SnappedTriangle& out) {
  const Vec2 p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(p[k].x) < kMaxCoordinate && std::abs(p[k].y) < kMaxCoordinate)) return false;
    // Round half away from zero, as llround does, without the library call.
    const double sx = p[k].x * double(kSubpixel), sy = p[k].y * double(kSubpixel);
    out.x[k] = std::int64_t(sx + (sx >= 0.0 ? 0.5 : -0.5));
    out.y[k] = std::int64_t(sy + (sy >= 0.0 ? 0.5 : -0.5));
  }
  const std::int64_t area2 =
      (out.x[1] - out.x[0]) * (out.y[2] - out.y[0]) - (out.y[1] - out.y[0]) * (out.x[2] - out.x[0]);
  if (area2 == 0) return false;
  out.key = index | (area2 < 0 ? kBackFacingBit : 0);
  const auto [xmin, xmax] = std::minmax({out.x[0], out.x[1], out.x[2]});
  const auto [ymin, ymax] = std::minmax({out.y[0], out.y[1], out.y[2]});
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
