#pragma once
// The tracer's dilation of run-length regions (run_grid.h): the cells within a distance of the
// visible pixels, exactly, at a cost of the rows times the runs within reach.

#include <cstdint>

#include "renderer/trace/run_grid.h"

namespace morphox::trace {

/// The cells within a squared distance of `threshold` (in cells) of a cell of a pixel of
/// `pixels`, on a grid of `scale` × `scale` cells per pixel, `width` × `height` cells: the
/// cells whose squared_distance_transform over those pixels' cells is ≤ threshold, found per
/// row from the pixel rows within reach (each run widened by the exact half-width of the
/// disc at its distance), so the cost is the rows times the runs within reach.
RunGrid dilate(const RunGrid& pixels, int scale, std::int64_t threshold, int width, int height);

}  // namespace morphox::trace
