#pragma once
/// Images of a scene's coordinate fields (`morphox fields`): each coordinate of its method
/// sampled on a pixel grid over the source, drawn in a colour map with the cage over it.

#include <cstddef>
#include <span>
#include <vector>

#include "morphox/errors.h"
#include "morphox/export.h"
#include "morphox/image.h"
#include "morphox/scene.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"

namespace morphox {

/// Every coordinate on a pixel grid: grid pixel (x, y) samples the source point
/// ((x + 0.5) / scale, (y + 0.5) / scale).
///
/// Fields are numbered as CoordinateField::evaluate orders its values (coordinates.h): field
/// i < n is the coordinate of vertex i (φ_i for green); for green, field n + j is ψ_j of edge
/// j (v_j → v_{j+1}).
struct CoordinateFieldGrid {
  int width = 0;
  int height = 0;
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::size_t cage_size = 0;
  std::size_t field_count = 0;  ///< cage_size, or 2 × cage_size for green
  double scale = 1.0;
  std::vector<float> values;  ///< width × height × field_count, pixel-major, row-major
  std::vector<bool> defined;  ///< width × height: false where the family is undefined
};

/// Samples the coordinates of `scene` (its method, rest cage, open edges and harmonic mesh) on
/// a grid of round(scale × source size) pixels (the size read from the header of scene.image),
/// in parallel; deterministic. Pixels outside the rest cage are undefined when the scene's
/// exterior is clear (for green: outside the cage and beyond no open edge), and where the
/// family is undefined (harmonic outside the cage). Throws ImageIoError when the image's size
/// cannot be read.
MORPHOX_API CoordinateFieldGrid sample_coordinate_fields(const Scene& scene, double scale);

/// The half-range of the ψ colour map: `requested` when > 0, else the largest |ψ_j| over every
/// edge and defined pixel of a green grid (0 for other methods or when nothing is defined).
MORPHOX_API double psi_colour_range(const CoordinateFieldGrid& grid, double requested);

/// The image of field `field` (< grid.field_count), grid-sized, transparent where undefined, the
/// cage (rest cage, source pixels) drawn over it in 1.5 px lines. Linear, premultiplied RGBA
/// (write it with write_frame).
/// - a vertex coordinate (φ_i): viridis over [0, 1] (values outside clamped), white cage,
///   vertex i marked by a dot (black in a white ring).
/// - ψ_j (green, field n + j): blue–white–red over [−psi_range, +psi_range] px (0 is white), so
///   one psi_range makes every ψ image comparable; dark grey cage with edge j drawn 4 px wide
///   in black. psi_range ≤ 0 means psi_colour_range(grid, 0).
MORPHOX_API Image coordinate_field_image(const CoordinateFieldGrid& grid,
                                         std::span<const Vec2> cage, std::size_t field,
                                         double psi_range = 0.0);

/// Every field image in one sheet, `columns` tiles across (0 = ⌈√n⌉), 2 transparent pixels
/// apart: the n vertex coordinates row-major in vertex order; for green the n ψ tiles follow in
/// edge order, starting on a new row (so the φ block sits above the ψ block).
MORPHOX_API Image coordinate_field_sheet(const CoordinateFieldGrid& grid,
                                         std::span<const Vec2> cage, int columns = 0,
                                         double psi_range = 0.0);

}  // namespace morphox
