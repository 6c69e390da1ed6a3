#pragma once
/// Coordinates of a scene's cage at arbitrary points, and images of each coordinate field
/// (the seed's figures): for `morphox fields`. The coordinates themselves come from
/// CoordinateSampler (exact_map.h). The grid, sampling a scene and the images are declared in
/// morphox/fields.h.

#include <span>
#include <vector>

#include "morphox/fields.h"
#include "morphox/image.h"
#include "morphox/scene.h"
#include "renderer/inspect/exact_map.h"
#include "renderer/render/render_settings.h"

namespace morphox {

/// Samples every field of settings.coordinate_spec() on a grid of round(scale × settings.source)
/// pixels, in parallel. Pixels outside the rest cage are left undefined when settings.exterior
/// is clear (for green: outside the cage and beyond no open edge).
CoordinateFieldGrid sample_coordinate_fields(const RenderSettings& settings, double scale);

/// Largest |ψ_j| over every edge and defined pixel of a green grid (0 for other methods or
/// when nothing is defined): the default half-range of the ψ colour map.
double max_abs_psi(const CoordinateFieldGrid& grid);

}  // namespace morphox
