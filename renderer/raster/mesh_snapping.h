#pragma once
/// What every pass that rasterizes the deformed mesh shares with the RGBA renderer: the drawn
/// triangles snapped for rasterization, their binning into bands of rows, and each triangle's
/// exact affine inverse. Using the same pieces is what makes the passes match the RGBA pixel
/// for pixel (same owner triangle, same source position).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "morphox/detail/default_init_allocator.h"
#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/double2.h"
#include "renderer/raster/rasterizer.h"
#include "renderer/raster/source_box.h"

namespace morphox {

/// to = (a·x + b·y + c, d·x + e·y + f) for a position (x, y).
struct Affine {
  double a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;
  Vec2 apply(double x, double y) const { return {a * x + b * y + c, d * x + e * y + f}; }
};

/// The affine map taking triangle (y0, y1, y2) onto (x0, x1, x2) vertex by vertex: on a drawn
/// triangle, canvas → source (the exact inverse of the piecewise-linear map). Identity for a
/// degenerate (y0, y1, y2).
/// Inline: the renderer calls it once per drawn triangle and band.
inline Affine source_from_canvas(Vec2 y0, Vec2 y1, Vec2 y2, Vec2 x0, Vec2 x1, Vec2 x2) {
  const Vec2 dy1 = y1 - y0, dy2 = y2 - y0;
  const double det = cross(dy1, dy2);
  Affine m;
  if (det == 0.0) return m;
  // M = X · Y⁻¹ with Y⁻¹ = [[dy2.y, −dy2.x], [−dy1.y, dy1.x]] / det. Four divisions rather
  // than one reciprocal: a triangle mapped onto itself then gives exactly the identity.
  // Lane by lane (x, then y) the scalar expressions a = (dx1.x·dy2.y − dx2.x·dy1.y) / det,
  // … c = x0.x − (a·y0.x + b·y0.y), two at a time: (a, d), (b, e), (c, f).
  const Double2 v0{x0.x, x0.y}, dx1 = Double2{x1.x, x1.y} - v0, dx2 = Double2{x2.x, x2.y} - v0;
  const Double2 ad = (dx1 * dy2.y - dx2 * dy1.y) / det;
  const Double2 be = (dx2 * dy1.x - dx1 * dy2.x) / det;
  const Double2 cf = v0 - (ad * y0.x + be * y0.y);
  m.a = ad[0];
  m.d = ad[1];
  m.b = be[0];
  m.e = be[1];
  m.c = cf[0];
  m.f = cf[1];
  return m;
}

/// The box of the source positions `m` gives the pixel centres of `t`'s rows and columns
/// (t.row_begin … t.row_end, t.col_begin … t.col_end): it holds those of every pixel `t`
/// claims, up to rounding (SourceBox::within's margin). Where it lies inside the image, a
/// renderer may sample the whole triangle without per-pixel edge tests. NaN (in no image) where
/// the terms exceed 2^30, so that rounding stays far below the margin: positions summed in
/// another order then differ by under 1e-6 px.
inline SourceBox source_box(const Affine& m, const SnappedTriangle& t) {
  const double x0 = t.col_begin + 0.5, x1 = t.col_end - 0.5;
  const double y0 = t.row_begin + 0.5, y1 = t.row_end - 0.5;
  const double ux0 = m.a * x0, ux1 = m.a * x1, uy0 = m.b * y0, uy1 = m.b * y1;
  const double vx0 = m.d * x0, vx1 = m.d * x1, vy0 = m.e * y0, vy1 = m.e * y1;
  constexpr double kLargest = double(1 << 30);
  const double largest =
      std::max({std::abs(ux0), std::abs(ux1), std::abs(uy0), std::abs(uy1), std::abs(vx0),
                std::abs(vx1), std::abs(vy0), std::abs(vy1), std::abs(m.c), std::abs(m.f)});
  if (!(largest <= kLargest)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {{nan, nan}, {nan, nan}};
  }
  return {{std::min(ux0, ux1) + std::min(uy0, uy1) + m.c,
           std::min(vx0, vx1) + std::min(vy0, vy1) + m.f},
          {std::max(ux0, ux1) + std::max(uy0, uy1) + m.c,
           std::max(vx0, vx1) + std::max(vy0, vy1) + m.f}};
}

/// The triangles of `mesh` snapped for a width × height canvas: slot t holds triangle t, or
/// an empty slot (SnappedTriangle::empty) where it is not drawn or culled (the same for any
/// thread count). Triangles outside the rest cage are drawn only with `draw_exterior`, or
/// where a non-empty `drawn` mask (Green partial cages, PreparedScene::drawn_triangles) says so.
using SnappedTriangles =
    std::vector<SnappedTriangle, detail::DefaultInitAllocator<SnappedTriangle>>;
SnappedTriangles snap_drawn_triangles(const RestMesh& mesh, bool draw_exterior,
                                      const std::vector<Vec2>& canvas_vertices, int width,
                                      int height, const std::vector<bool>& drawn = {});

/// For each band of rows of a canvas, the triangles whose rows reach it.
struct TriangleBands {
  /// Band by band, indices into the snapped triangles, increasing within each band.
  std::vector<std::uint32_t> items;
  /// Band b's items are [start[b], start[b + 1]).
  std::vector<std::size_t> start;

  std::size_t count() const { return start.empty() ? 0 : start.size() - 1; }
  std::span<const std::uint32_t> band(std::size_t b) const {
    return {items.data() + start[b], start[b + 1] - start[b]};
  }
};

/// Bins the non-empty triangles of `snapped` into bands of `band_rows` rows of a canvas
/// `height` rows tall (in parallel; the result is the same for any thread count).
TriangleBands bin_triangles_by_band(std::span<const SnappedTriangle> snapped, int height,
                                    int band_rows);

}  // namespace morphox
