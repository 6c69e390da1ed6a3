#pragma once
/// Triangle rasterization with exact coverage: vertices snapped to 1/256 px fixed point,
/// integer edge functions and a top-left fill rule, so that every pixel centre of a
/// triangulated, injectively mapped region is claimed by exactly one triangle.
/// Overlaps (folds) are resolved per pixel by a key — front-facing before back-facing,
/// then the lower triangle index — so the result does not depend on the order or the
/// thread in which triangles are drawn.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/vec2.h"

namespace morphox {

/// Pixel owners for a band of rows: owner key per pixel, kNoOwner where nothing covers it.
constexpr std::int32_t kNoOwner = INT32_MAX;
constexpr std::int32_t kBackFacingBit = 1 << 30;

/// A triangle prepared for rasterization (fixed-point canvas coordinates).
struct SnappedTriangle {
  std::array<std::int64_t, 3> x{};
  std::array<std::int64_t, 3> y{};
  std::int32_t key = 0;  ///< triangle index, | kBackFacingBit if its orientation flipped
  int row_begin = 0;     ///< first pixel row whose centre may be covered
  int row_end = 0;       ///< one past the last
  int col_begin = 0;
  int col_end = 0;
};

/// Snaps deformed triangle `index` (canvas pixel space) for a width × height canvas.
/// Returns false for triangles that are degenerate after snapping, lie off the canvas, or
/// have a vertex beyond ±2^21 px (culled).
bool snap_triangle(Vec2 a, Vec2 b, Vec2 c, std::int32_t index, int width, int height,
                   SnappedTriangle& out);

/// Draws `triangle` into a band of rows [row_begin, row_end): `band_owners` holds
/// (row_end − row_begin) × width keys, row row_begin first; the minimum key per pixel is kept.
void rasterize_triangle(const SnappedTriangle& triangle, int width, int row_begin, int row_end,
                        std::span<std::int32_t> band_owners);

/// Adds 1 to `counts` (width × height) for every pixel centre the triangle claims, ignoring
/// keys: with an injective mesh every covered pixel ends up with exactly 1 (tests, checks).
void count_triangle_coverage(const SnappedTriangle& triangle, int width, int height,
                             std::span<std::int32_t> counts);

/// Fixed-point scale of snapped coordinates (units per pixel).
constexpr std::int64_t kSubpixel = 256;

}  // namespace morphox
