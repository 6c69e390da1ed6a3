#pragma once
/// Coordinates of a fixed set of points (the rest mesh's vertices) against the rest cage,
/// computed once per render, and their use per frame: deformed point = table × pose.

#include <cstddef>
#include <span>
#include <vector>

#include "renderer/mesh/rest_mesh.h"
#include "scene/scene.h"

namespace morphox {

struct CoordinateTable {
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::size_t point_count = 0;
  std::size_t cage_size = 0;
  /// point_count × cage_size, row-major: phi[p * cage_size + i] = c_i(point p).
  std::vector<double> phi;
  /// Green only: point_count × cage_size, psi[p * cage_size + j] for edge j.
  std::vector<double> psi;
};

/// Mean-value (or raw Green: φ and ψ) coordinates of every point against `cage` (user order),
/// in parallel.
CoordinateTable build_point_coordinates(CoordinateMethod method, std::span<const Vec2> cage,
                                        std::span<const Vec2> points);

/// Green coordinates of the partial-cage map (green_map.h) for mesh vertices, in parallel:
/// point p uses branch branches[p] (kGreenInterior, an open edge, or kGreenNotDrawn: zeros) and
/// its place on the cage locations[p], so vertices on the cage get the interior limit and
/// vertices beyond an open edge its continuation. All three spans have one entry per point.
CoordinateTable build_green_point_coordinates(std::span<const Vec2> cage,
                                              std::span<const Vec2> points,
                                              std::span<const CageLocation> locations,
                                              std::span<const int> branches);

/// Deformed positions of the table's points for the deformed cage `pose` (same vertex order as
/// `rest`): Σ φ_i pose_i, plus Σ ψ_j s_j n'_j for Green (the deformed edge normals × scales are
/// computed once per call). out.size() must equal table.point_count.
void deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                   std::span<const Vec2> pose, std::span<Vec2> out);

}  // namespace morphox
