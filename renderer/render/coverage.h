#pragma once
/// Which canvas pixels a pose's render covers: the `coverage` pass and the mesh overlap count.

#include <cstdint>
#include <vector>

#include "renderer/render/prepare.h"
#include "scene/timeline.h"

namespace morphox {

/// How many drawn triangles claim each canvas pixel centre (forward mapping; diagnostics and
/// tests: 1 everywhere inside an injectively deformed region).
std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Pose& pose);

/// Fraction of each canvas pixel (width × height, row-major) covered by the rendered region of
/// `pose`: the `coverage` pass. Exact area where the region's boundary (the deformed edge of
/// the drawn mesh, or the pose polygon for inverse mapping) crosses a pixel, else 1 inside and
/// 0 outside; the same weights render_pose gives the RGBA there (without the feather, which is
/// a look, not geometry).
std::vector<float> render_coverage(const PreparedScene& prepared, const Pose& pose);

}  // namespace morphox
