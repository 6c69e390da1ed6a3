#pragma once
/// How far the rendered (piecewise-linear) map is from the exact coordinate map.

#include <cstddef>

#include "renderer/render/prepare.h"
#include "morphox/scene.h"
#include "scene/timeline.h"

namespace morphox {

struct MapError {
  double max_px = 0.0;
  double median_px = 0.0;
  double p99_px = 0.0;
  std::size_t samples = 0;
};

/// Compares, at four fixed interior points of every drawn mesh triangle (its centroid and
/// the points with barycentrics (2/3, 1/6, 1/6) and permutations), the triangle-interpolated
/// deformed position with the exact one Σ c_i(x) v'_i for `pose` (for green, green_map of the
/// triangle's branch, so open-edge regions are measured too). Forward mapping only.
MapError measure_map_error(const PreparedScene& prepared, const Pose& pose);

}  // namespace morphox
