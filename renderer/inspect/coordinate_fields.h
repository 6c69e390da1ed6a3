#pragma once
/// Coordinates of a scene's cage at arbitrary points, and images of each coordinate field
/// (the seed's figures): for `morphox fields`. The coordinates themselves come from
/// CoordinateSampler (exact_map.h).

#include <span>
#include <vector>

#include "morphox/image.h"
#include "renderer/inspect/exact_map.h"
#include "morphox/scene.h"

namespace morphox {

/// All coordinates on a pixel grid: grid pixel (x, y) samples source point
/// ((x + 0.5) / scale, (y + 0.5) / scale).
///
/// Fields are numbered as CoordinateSampler::evaluate orders its values: field i < n is the
/// coordinate of vertex i (φ_i for green); for green, field n + j is ψ_j of edge j.
struct CoordinateFieldGrid {
  int width = 0;
  int height = 0;
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::size_t cage_size = 0;
  std::size_t field_count = 0;  ///< cage_size, or 2 × cage_size for green
  double scale = 1.0;
  std::vector<float> values;  ///< width × height × field_count, pixel-major
  std::vector<bool> defined;  ///< width × height: false where the family is undefined
};

/// Samples every field on a grid of round(scale × source size) pixels, in parallel. Pixels
/// outside the rest cage are left undefined when settings.exterior is clear (for green: outside
/// the cage and beyond no open edge).
CoordinateFieldGrid sample_coordinate_fields(const RenderSettings& settings, int source_width,
                                             int source_height, double scale);

/// The same over the size of the scene's source image (scene.image, read_image_size; throws
/// ImageIoError when it cannot be read): what `morphox fields` draws.
CoordinateFieldGrid sample_coordinate_fields(const Scene& scene, double scale);

/// Largest |ψ_j| over every edge and defined pixel of a green grid (0 for other methods or
/// when nothing is defined): the default half-range of the ψ colour map.
double max_abs_psi(const CoordinateFieldGrid& grid);

/// The ψ half-range images of `grid` use: `requested` when > 0, else max_abs_psi(grid).
double psi_colour_range(const CoordinateFieldGrid& grid, double requested);

/// The image of field `field`, transparent where undefined, the cage drawn over it
/// (1.5 px lines). Linear, premultiplied RGBA (write it with write_frame).
/// - a vertex coordinate (φ_i): viridis over [0, 1] (values outside are clamped), white cage,
///   vertex i marked by a dot (black in a white ring).
/// - ψ_j (green, field n + j): blue_white_red over [−psi_range, +psi_range] px (ψ / psi_range,
///   clamped; 0 is white), so one psi_range makes every ψ image comparable; dark grey cage
///   with edge j drawn 4 px wide in black. psi_range ≤ 0 means max_abs_psi(grid).
Image coordinate_field_image(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             std::size_t field, double psi_range = 0.0);

/// All field images in one sheet, `columns` tiles across (0 = ⌈√n⌉), separated by 2
/// transparent pixels: the n vertex coordinates row-major in vertex order; for green the n ψ
/// tiles follow in edge order, starting on a new row (so the φ block sits above the ψ block).
Image coordinate_field_sheet(const CoordinateFieldGrid& grid, std::span<const Vec2> cage,
                             int columns = 0, double psi_range = 0.0);

}  // namespace morphox
