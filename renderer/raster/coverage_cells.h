#pragma once
/// Exact area coverage along the boundary of a polygonal region (the "cells" method of
/// FreeType's smooth rasterizer and font-rs): each directed boundary segment deposits, in
/// every pixel it crosses, its signed height (`cover`) and the signed area between it and the
/// pixel's right edge; a left-to-right sweep of a row then gives every crossed pixel the exact
/// integral of the winding number over it. The region's coverage of the pixel is that integral's
/// absolute value clamped to 1: exact for any region whose winding number is 0 or ±1, which is
/// what an injectively deformed mesh boundary bounds (and interior folds, which do not change
/// the winding of the boundary, still give the union's area). Pixels the boundary does not
/// touch lie wholly inside or outside the region and get no cell.

#include <cstdint>
#include <span>
#include <vector>

#include "morphox/vec2.h"

namespace morphox {

/// A directed segment of a region's boundary in canvas pixel space. Segments of one closed
/// boundary must be consistently oriented (each as it runs in its own triangle); `key` names
/// what the pixels it crosses take their colour from (e.g. the triangle index).
struct BoundarySegment {
  Vec2 from;
  Vec2 to;
  std::int32_t key = 0;
};

/// A pixel the boundary touches, with the exact fraction of it inside the region.
struct CoverageCell {
  int col = 0;
  int row = 0;
  float coverage = 0.0f;
  std::int32_t key = 0;  ///< the lowest key among the segments touching the pixel
};

/// The cells of canvas rows [row_begin, row_end) (width pixels each) touched by the segments
/// `indices` of `segments`, sorted by row then column. Every segment of the boundary that
/// crosses one of these rows must be listed, wherever it lies in x (segments left of the
/// canvas still contribute to the rows they cross). Non-finite segments are ignored.
std::vector<CoverageCell> coverage_cells(std::span<const BoundarySegment> segments,
                                         std::span<const std::uint32_t> indices, int width,
                                         int row_begin, int row_end);

}  // namespace morphox
