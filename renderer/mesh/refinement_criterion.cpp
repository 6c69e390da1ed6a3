#include "renderer/mesh/refinement_criterion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/affine_fit.h"
#include "core/ordered_sum.h"

namespace morphox {

std::vector<double> local_displacements(std::span<const Vec2> cage,
                                        std::span<const std::vector<Vec2>> poses) {
  const std::size_t n = cage.size();
  std::vector<double> delta(n, 0.0);
  std::vector<Vec2> d(n);
  for (const std::vector<Vec2>& pose : poses) {
    if (pose.size() != n)
      throw std::invalid_argument("local_displacements: pose size != cage size");
    // The displacement beyond the pose's affine part over the whole cage (0 for affine poses),
    // and how far it leaves the straight interpolation of its two neighbours' along the cage
    // (by arc length): what the map must bend at i. A fit of a few neighbours would not do: an
    // affine one matches a zig-zag straightened onto a line by collapsing its normal, though
    // the interior next to it is bent by the whole amplitude.
    const std::optional<AffineFit> global = fit_affine(cage, pose);
    for (std::size_t j = 0; j < n; ++j) d[j] = pose[j] - (global ? (*global)(cage[j]) : cage[j]);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t before = (i + n - 1) % n, after = (i + 1) % n;
      const double l_before = length(cage[i] - cage[before]);
      const double l_after = length(cage[after] - cage[i]);
      const double total = l_before + l_after;
      const Vec2 straight = total > 0.0
                                ? (l_after / total) * d[before] + (l_before / total) * d[after]
                                : 0.5 * (d[before] + d[after]);
      delta[i] = std::max(delta[i], length(d[i] - straight));
    }
  }
  return delta;
}

}  // namespace morphox

namespace morphox::mesh_detail {

double RefinementCriterion::error(std::span<const double> difference) const {
  double e = 0.0;
  if (positions) {
    // Squared lengths, one square root (as InterpolationErrors::error_at).
    for (std::size_t k = 0; k + 1 < difference.size(); k += 2) {
      e = std::max(e, difference[k] * difference[k] + difference[k + 1] * difference[k + 1]);
    }
    e = std::sqrt(e);
  } else {
    for (double d : difference) e += std::abs(d);
  }
  return e;
}

RefinementCriterion refinement_criterion(std::span<const Vec2> cage, const MeshOptions& options) {
  RefinementCriterion c;
  const int n = int(cage.size());
  if (options.poses.empty()) {
    c.values = options.coordinates;
    c.count = n;
    c.positions = false;
    c.tolerance = options.tolerance;
    c.vertex_tolerance.assign(cage.size(), options.tolerance);
    return c;
  }
  const std::size_t poses = options.poses.size();
  if (options.pose_maps) {
    c.values = options.pose_maps;  // all maps at once (MeanValueMaps)
  } else {
    // The map of every pose, from the coordinates: Σ_i c_i(x) pose_i, as two dot products per
    // pose over its x and its y column (pose-major, so each is one contiguous vectorised loop).
    auto columns = std::make_shared<std::vector<double>>(2 * std::size_t(n) * poses);
    for (std::size_t p = 0; p < poses; ++p) {
      for (int i = 0; i < n; ++i) {
        (*columns)[(2 * p) * n + i] = options.poses[p][i].x;
        (*columns)[(2 * p + 1) * n + i] = options.poses[p][i].y;
      }
    }
    const CoordinateFunction coordinates = options.coordinates;
    c.values = [coordinates, columns, n](Vec2 x, std::span<double> out) {
      thread_local std::vector<double> scratch;
      scratch.resize(std::size_t(n));
      coordinates(x, scratch);
      const std::span<const double> all(*columns);
      for (std::size_t k = 0; k < out.size(); ++k) {
        out[k] = ordered_dot(scratch, all.subspan(k * std::size_t(n), std::size_t(n)));
      }
    };
  }
  c.count = int(2 * poses);
  c.positions = true;
  // The values at a vertex and at a checked point may each be off by pose_map_error.
  c.tolerance = options.map_tolerance - (options.pose_maps ? 2.0 * options.pose_map_error : 0.0);
  const std::vector<double> delta = local_displacements(cage, options.poses);
  c.vertex_tolerance.resize(cage.size());
  for (std::size_t i = 0; i < cage.size(); ++i) {
    c.vertex_tolerance[i] = delta[i] > 0.0 ? options.map_tolerance / delta[i] : 0.0;
  }
  return c;
}

}  // namespace morphox::mesh_detail
