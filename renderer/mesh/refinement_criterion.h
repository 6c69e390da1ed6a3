#pragma once
// Internal to renderer/mesh: what the refinement measures. Either the summed interpolation
// error of the n coordinates, Σ_i |c_i − I_h c_i| ≤ tolerance (no poses), or — with poses —
// the error of the piecewise-linear map itself in pixels, max_p |F_p − I_h F_p| ≤
// map_tolerance, F_p = Σ_i c_i pose_p,i (docs/math.md §4.2). Both are "values per point whose
// linear interpolation is checked", so the size field and the a-posteriori check share them.

#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox::mesh_detail {

struct RefinementCriterion {
  /// Evaluates `count` values at a point: the n coordinates, or (x, y) of every pose's map.
  CoordinateFunction values;
  int count = 0;
  /// True: the values are (x, y) pairs and a point's error is the largest pair's length;
  /// false: the error is Σ |value|.
  bool positions = false;
  /// Bound on a point's error (options.tolerance or options.map_tolerance).
  double tolerance = 0.0;
  /// Per cage vertex: the coordinate tolerance its vertex grading uses (SizeField). Without
  /// poses, options.tolerance everywhere; with poses, map_tolerance / δ_i where δ_i is the
  /// largest non-affine displacement of vertex i relative to its neighbours over the poses
  /// (local_displacements), or 0 where no pose bends the cage there (no vertex grading).
  std::vector<double> vertex_tolerance;

  /// The error of one point from its values minus their interpolation.
  double error(std::span<const double> difference) const;
};

/// The criterion of options (whose `coordinates` must be set).
RefinementCriterion refinement_criterion(std::span<const Vec2> cage, const MeshOptions& options);

}  // namespace morphox::mesh_detail
