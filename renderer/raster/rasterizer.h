#pragma once
/// Triangle rasterization with exact coverage: vertices snapped to 1/256 px fixed point,
/// integer edge functions and a top-left fill rule, so that every pixel centre of a
/// triangulated, injectively mapped region is claimed by exactly one triangle.
/// Overlaps (folds) are resolved per pixel by a key — front-facing before back-facing,
/// then the lower triangle index — so the result does not depend on the order or the
/// thread in which triangles are drawn.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {

/// Pixel owners for a band of rows: owner key per pixel, kNoOwner where nothing covers it.
constexpr std::int32_t kNoOwner = INT32_MAX;
constexpr std::int32_t kBackFacingBit = 1 << 30;

/// The ownership rule: a triangle claiming a pixel centre takes it when its key is lower than
/// the pixel's `owner` so far, so the lowest key wins whatever the drawing order. Returns
/// whether it took it (owner is then `key`).
[[gnu::always_inline]] inline bool claim_pixel(std::int32_t& owner, std::int32_t key) {
  if (key >= owner) return false;
  owner = key;
  return true;
}

/// Fixed-point scale of snapped coordinates (units per pixel).
constexpr std::int64_t kSubpixel = 256;

/// A triangle prepared for rasterization (fixed-point canvas coordinates). Trivial, so that
/// per-frame arrays of them need no clearing: snap_triangle sets every field.
struct SnappedTriangle {
  std::array<std::int32_t, 3> x;  ///< |x|, |y| < 2^21 px · kSubpixel = 2^29
  std::array<std::int32_t, 3> y;
  std::int32_t key;  ///< triangle index, | kBackFacingBit if its orientation flipped
  int row_begin;     ///< first pixel row whose centre may be covered
  int row_end;       ///< one past the last
  int col_begin;
  int col_end;

  /// True for a slot that draws nothing (SnappedTriangles keeps one per mesh triangle).
  bool empty() const { return row_begin >= row_end; }
  static SnappedTriangle empty_slot(std::int32_t index) {
    return {{0, 0, 0}, {0, 0, 0}, index, 0, 0, 0, 0};
  }
};

/// A canvas position in fixed point (kSubpixel units), rounded half away from zero; x is
/// kFarPoint for positions beyond ±2^21 px (or NaN), which cull their triangles.
struct SnappedPoint {
  std::int32_t x;
  std::int32_t y;
};
constexpr std::int32_t kFarPoint = INT32_MIN;

/// Inline: the renderer snaps every deformed mesh vertex once per frame.
inline SnappedPoint snap_point(Vec2 p) {
  constexpr double kMaxCoordinate = double(1 << 21);
  if (!(std::abs(p.x) < kMaxCoordinate && std::abs(p.y) < kMaxCoordinate)) return {kFarPoint, 0};
  // Round half away from zero, as llround does, without the library call.
  const double sx = p.x * double(kSubpixel), sy = p.y * double(kSubpixel);
  return {std::int32_t(sx + (sx >= 0.0 ? 0.5 : -0.5)), std::int32_t(sy + (sy >= 0.0 ? 0.5 : -0.5))};
}

namespace raster_detail {

// kSubpixel as a shift: an arithmetic right shift is floor division, for negative values too.
constexpr int kSubpixelBits = 8;
static_assert(kSubpixel == std::int64_t(1) << kSubpixelBits);

// Smallest pixel index whose centre (i + 0.5) · kSubpixel is ≥ v (fixed point).
inline int first_centre_at_or_after(std::int64_t v) {
  // centre(i) = i·S + S/2 ≥ v  ⇔  i ≥ (v − S/2) / S: the ceiling, ⌊(v − S/2 + S − 1) / S⌋
  return int((v + kSubpixel / 2 - 1) >> kSubpixelBits);
}

// One past the largest pixel index whose centre is ≤ v: ⌊(v − S/2) / S⌋ + 1.
inline int last_centre_before_or_at(std::int64_t v) {
  return int((v - kSubpixel / 2) >> kSubpixelBits) + 1;
}

}  // namespace raster_detail

/// Snaps deformed triangle `index` from its vertices' snapped positions for a width × height
/// canvas. Returns false (leaving `out` unspecified) for triangles that are degenerate after
/// snapping, lie off the canvas, or have a vertex at kFarPoint (culled). Inline: called once
/// per mesh triangle and frame.
inline bool snap_triangle_from_points(SnappedPoint a, SnappedPoint b, SnappedPoint c,
                                      std::int32_t index, int width, int height,
                                      SnappedTriangle& out) {
  using namespace raster_detail;
  if (a.x == kFarPoint || b.x == kFarPoint || c.x == kFarPoint) return false;
  out.x = {a.x, b.x, c.x};
  out.y = {a.y, b.y, c.y};
  const std::int64_t area2 = (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) -
                             (std::int64_t(b.y) - a.y) * (std::int64_t(c.x) - a.x);
  if (area2 == 0) return false;
  out.key = index | (area2 < 0 ? kBackFacingBit : 0);
  const std::int32_t xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
  const std::int32_t ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
  out.col_begin = std::max(0, first_centre_at_or_after(xmin));
  out.col_end = std::min(width, last_centre_before_or_at(xmax));
  out.row_begin = std::max(0, first_centre_at_or_after(ymin));
  out.row_end = std::min(height, last_centre_before_or_at(ymax));
  return out.col_begin < out.col_end && out.row_begin < out.row_end;
}

/// Snaps deformed triangle `index` (canvas pixel space) for a width × height canvas: the
/// same as snapping its vertices with snap_point first.
inline bool snap_triangle(Vec2 a, Vec2 b, Vec2 c, std::int32_t index, int width, int height,
                          SnappedTriangle& out) {
  return snap_triangle_from_points(snap_point(a), snap_point(b), snap_point(c), index, width,
                                   height, out);
}

namespace raster_detail {

struct Edge {
  // F(P) = a·P.x + b·P.y + c ≥ 0 ⇔ P is inside with respect to this edge (ties resolved).
  std::int64_t a = 0, b = 0, c = 0;
};

/// Edge u→v of a triangle whose third vertex is w, in a canonical direction so that the two
/// triangles sharing an edge evaluate exactly opposite functions (top-left rule applied).
/// Always inlined: set up three times per triangle and band of rows.
[[gnu::always_inline]] inline Edge make_edge(std::int64_t ux, std::int64_t uy, std::int64_t vx,
                                             std::int64_t vy, std::int64_t wx, std::int64_t wy) {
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

/// Calls visit(row, col_begin, col_end) for every row of [row_begin, row_end) in which `t`
/// claims pixel centres under the top-left rule; they are the columns [col_begin, col_end) (a
/// triangle meets a row in one interval). Always inlined, so that the caller's per-pixel work
/// inlines into its loop over the span.
template <typename Visit>
[[gnu::always_inline]] inline void for_each_claimed_span(const SnappedTriangle& t, int row_begin,
                                                         int row_end, Visit visit) {
  using raster_detail::make_edge;
  const int r0 = row_begin > t.row_begin ? row_begin : t.row_begin;
  const int r1 = row_end < t.row_end ? row_end : t.row_end;
  if (r0 >= r1) return;
  const raster_detail::Edge e[3] = {make_edge(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2]),
                                    make_edge(t.x[1], t.y[1], t.x[2], t.y[2], t.x[0], t.y[0]),
                                    make_edge(t.x[2], t.y[2], t.x[0], t.y[0], t.x[1], t.y[1])};
  constexpr std::int64_t half = kSubpixel / 2;
  const std::int64_t px0 = std::int64_t(t.col_begin) * kSubpixel + half;
  const std::int64_t s0 = e[0].a * kSubpixel, s1 = e[1].a * kSubpixel, s2 = e[2].a * kSubpixel;
  const int col_end = t.col_end;
  for (int row = r0; row < r1; ++row) {
    const std::int64_t py = std::int64_t(row) * kSubpixel + half;
    std::int64_t f0 = e[0].a * px0 + e[0].b * py + e[0].c;
    std::int64_t f1 = e[1].a * px0 + e[1].b * py + e[1].c;
    std::int64_t f2 = e[2].a * px0 + e[2].b * py + e[2].c;
    int col = t.col_begin;
    for (; col < col_end && (f0 | f1 | f2) < 0; ++col) f0 += s0, f1 += s1, f2 += s2;
    const int first = col;
    for (; col < col_end && (f0 | f1 | f2) >= 0; ++col) f0 += s0, f1 += s1, f2 += s2;
    if (first < col) visit(row, first, col);
  }
}

/// Calls visit(col, row) for every pixel centre of rows [row_begin, row_end) that `t` claims
/// under the top-left rule.
template <typename Visit>
void for_each_claimed_pixel(const SnappedTriangle& t, int row_begin, int row_end, Visit visit) {
  for_each_claimed_span(t, row_begin, row_end, [&visit](int row, int first, int last) {
    for (int col = first; col < last; ++col) visit(col, row);
  });
}

/// Draws `triangle` into a band of rows [row_begin, row_end): `band_owners` holds
/// (row_end − row_begin) × width keys, row row_begin first; each pixel keeps the lowest key
/// (claim_pixel).
void rasterize_triangle(const SnappedTriangle& triangle, int width, int row_begin, int row_end,
                        std::span<std::int32_t> band_owners);

/// Adds 1 to `counts` (width × height) for every pixel centre the triangle claims, ignoring
/// keys: with an injective mesh every covered pixel ends up with exactly 1 (tests, checks).
void count_triangle_coverage(const SnappedTriangle& triangle, int width, int height,
                             std::span<std::int32_t> counts);

}  // namespace morphox
