#pragma once
/// Coordinates of a fixed set of points (the rest mesh's vertices) against the rest cage,
/// computed once per render, and their use per frame: deformed point = table × pose.

#include <atomic>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "morphox/settings.h"
#include "renderer/deform/pose_basis.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

/// The coordinates are stored as 32-bit floats, each rounded once from its double value, and
/// used in the displacement form Y = X + Σ c_i (pose_i − rest_i) (deform_points), whose
/// rounding error is at most 2⁻²⁴ · Σ_i |c_i| · max_i |pose_i − rest_i| (docs/math.md §4.2:
/// 6e-5 px per 1000 px of motion for coordinates with Σ|c_i| = 1, against 1/256 px snapping).
///
/// Pose-basis form (`basis` set, docs/math.md §4.8): instead of φ and ψ the table holds the map
/// of each direction of a PoseBasis at each point, and renders the poses of its span: Y =
/// fit(X) + Σ_j c_j M_j(X), 2·dimension floats per point instead of the cage size; each M_j
/// rounded to float once, so the error is at most 2⁻²⁴ · Σ_j |c_j| · |M_j(X)| plus the dropped
/// remainder of the pose (kPoseSpanTolerance times Σ|c_i|) and, for mean value maps of cages
/// of 64 vertices or more (MeanValueMaps' far field), 10⁻⁶ · Σ_j |c_j| · max_i |q_j,i|.
struct CoordinateTable {
  CoordinateMethod method = CoordinateMethod::mean_value;
  std::size_t point_count = 0;
  std::size_t cage_size = 0;
  /// The rest positions of the points (the mesh vertices): deform_points adds the
  /// displacement to them.
  std::vector<Vec2> points;
  /// point_count × cage_size, row-major: phi[p * cage_size + i] = c_i(point p).
  std::vector<float> phi;
  /// Green only: point_count × cage_size, psi[p * cage_size + j] for edge j.
  std::vector<float> psi;
  /// Green only: each point's branch of the partial-cage map (green_map.h).
  std::vector<int> green_branches;

  /// Pose-basis form only: the basis, and point_count × 2·dimension floats — basis_maps[p · 2d +
  /// 2j] and [… + 1] are the x and y displacement of point p for a unit coefficient of direction
  /// j (phi and psi are then empty).
  std::optional<PoseBasis> basis;
  std::vector<float> basis_maps;

  /// Bytes of phi, psi and basis_maps.
  std::size_t bytes() const {
    return (phi.size() + psi.size() + basis_maps.size()) * sizeof(float);
  }
};

/// Bytes of the table of `points` points against a cage of `cage_size` vertices (Green stores
/// ψ too), or of the pose-basis table for `basis` when given: the size estimate before building
/// it.
std::size_t coordinate_table_bytes(CoordinateMethod method, std::size_t points,
                                   std::size_t cage_size, const PoseBasis* basis = nullptr);

/// Mean-value (or raw Green: φ and ψ) coordinates of every point against `cage` (user order),
/// in parallel. The builders here throw Cancelled once `cancel` (core/cancel.h) is set, polled
/// per block of points of a few milliseconds' work whatever the cage size.
CoordinateTable build_point_coordinates(CoordinateMethod method, std::span<const Vec2> cage,
                                        std::span<const Vec2> points,
                                        const std::atomic<bool>* cancel = nullptr);

/// Green coordinates of the partial-cage map (green_map.h) for mesh vertices, in parallel:
/// point p uses branch branches[p] (kGreenInterior, an open edge, or kGreenNotDrawn: zeros) and
/// its place on the cage locations[p], so vertices on the cage get the interior limit and
/// vertices beyond an open edge its continuation. All three spans have one entry per point.
CoordinateTable build_green_point_coordinates(std::span<const Vec2> cage,
                                              std::span<const Vec2> points,
                                              std::span<const CageLocation> locations,
                                              std::span<const int> branches,
                                              const std::atomic<bool>* cancel = nullptr);

/// The pose-basis table of mean value (or Green, with `locations` and `branches` as for
/// build_green_point_coordinates) coordinates at `points`, in parallel: Green evaluates each
/// point's coordinates once without storing them; mean value evaluates the directions' maps
/// through MeanValueMaps (exact near the cage, the far field interpolated within the bound above).
CoordinateTable build_basis_point_maps(CoordinateMethod method, const PoseBasis& basis,
                                       std::span<const Vec2> cage, std::span<const Vec2> points,
                                       std::span<const CageLocation> locations = {},
                                       std::span<const int> branches = {},
                                       const std::atomic<bool>* cancel = nullptr);

/// Whether deform_points can give `pose`: always for the coordinate form, inside the basis's
/// span for the pose-basis form.
bool table_renders_pose(const CoordinateTable& table, std::span<const Vec2> rest,
                        std::span<const Vec2> pose);

/// Deformed positions of the table's points for the deformed cage `pose` (same vertex order as
/// `rest`): Σ φ_i pose_i, plus Σ ψ_j s_j n'_j for Green (the deformed edge normals × scales are
/// computed once per call), evaluated as X + Σ φ_i (pose_i − rest_i) (+ Σ ψ_j (s_j n'_j −
/// n_j)), which is the same by linear reproduction and exact for pose = rest. A pose-basis
/// table gives fit(X) + Σ_j c_j M_j(X) for the pose's decomposition, and throws
/// std::invalid_argument for a pose outside its span (table_renders_pose; the mesh-level
/// deform_mesh_vertices evaluates those directly). out.size() must equal table.point_count.
void deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                   std::span<const Vec2> pose, std::span<Vec2> out);

/// Same, returning false (out untouched) instead of throwing for a pose outside a pose-basis
/// table's span: one decomposition of the pose, for callers with a fallback.
bool try_deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                       std::span<const Vec2> pose, std::span<Vec2> out);

/// Mean value or Green: what deform_points of the coordinate-form table would give, bit for bit,
/// evaluating each point's coordinates on the fly (rounded to float as the table stores them)
/// instead of reading them: how a pose-basis table renders a pose outside its span. `locations`
/// (Green): each point's place on the cage, as for build_green_point_coordinates.
void deform_points_directly(const CoordinateTable& table, std::span<const CageLocation> locations,
                            std::span<const Vec2> rest, std::span<const Vec2> pose,
                            std::span<Vec2> out);

}  // namespace morphox
