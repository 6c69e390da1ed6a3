#pragma once
/// What every pass that rasterizes the deformed mesh shares with the RGBA renderer: the drawn
/// triangles snapped for rasterization, their binning into bands of rows, and each triangle's
/// exact affine inverse. Using the same pieces is what makes the passes match the RGBA pixel
/// for pixel (same owner triangle, same source position).

#include <cstdint>
#include <vector>

#include "renderer/mesh/rest_mesh.h"
#include "renderer/raster/rasterizer.h"
#include "scene/vec2.h"

namespace morphox {

/// to = (a·x + b·y + c, d·x + e·y + f) for a position (x, y).
struct Affine {
  double a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;
  Vec2 apply(double x, double y) const { return {a * x + b * y + c, d * x + e * y + f}; }
};

/// The affine map taking triangle (y0, y1, y2) onto (x0, x1, x2) vertex by vertex: on a drawn
/// triangle, canvas → source (the exact inverse of the piecewise-linear map). Identity for a
/// degenerate (y0, y1, y2).
Affine source_from_canvas(Vec2 y0, Vec2 y1, Vec2 y2, Vec2 x0, Vec2 x1, Vec2 x2);

/// The triangles of `mesh` that are drawn, snapped for a width × height canvas, in triangle
/// order (the same for any thread count). Triangles outside the rest cage are drawn only with
/// `draw_exterior`, or where a non-empty `drawn` mask (Green partial cages,
/// PreparedScene::drawn_triangles) says so.
std::vector<SnappedTriangle> snap_drawn_triangles(const RestMesh& mesh, bool draw_exterior,
                                                  const std::vector<Vec2>& canvas_vertices,
                                                  int width, int height,
                                                  const std::vector<bool>& drawn = {});

/// For each band of `band_rows` rows of a canvas `height` rows tall, the indices into
/// `snapped` of the triangles whose rows reach it, in increasing order.
std::vector<std::vector<std::uint32_t>> bin_triangles_by_band(
    const std::vector<SnappedTriangle>& snapped, int height, int band_rows);

}  // namespace morphox
