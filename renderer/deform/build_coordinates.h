#pragma once
/// The one place a render's coordinate table is built, for every coordinate method: the
/// coordinates of the rest mesh's vertices against the rest cage.

#include <atomic>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "morphox/settings.h"
#include "renderer/deform/coordinate_table.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

/// What decides the table besides the cage and the mesh.
struct CoordinateOptions {
  CoordinateMethod method = CoordinateMethod::mean_value;
  /// Green only: edges (j = v_j → v_{j+1}, user order) the map continues through.
  std::vector<int> green_open_edges;
  /// When set, the table is built in its pose-basis form for this basis (table_pose_basis).
  std::optional<PoseBasis> basis;
  /// Neither decides the table (nor is part of the cache key): set from any thread to stop the
  /// build, which then throws Cancelled (core/cancel.h); called on the calling thread as each
  /// step starts ("coordinates", or "harmonic ordering", "harmonic factorization" and
  /// "harmonic solve").
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(std::string_view)> on_step;
};

/// Coordinates of every vertex of `mesh` against `rest_cage` (user order), in parallel.
/// - mean_value: the closed form per vertex (build_point_coordinates).
/// - harmonic: the FEM solve on `mesh` itself (the render mesh is the FEM mesh), so `mesh`
///   must be a harmonic mesh of this cage (mesh_options_for).
/// - green: the partial-cage map (green_map.h). `mesh` must have been split per branch first
///   (split_green_branches, the step before this one: vertices shared by triangles of branches
///   whose values differ are duplicated), and `vertex_branches` is what that returned, one
///   branch per vertex; each vertex gets the coordinates of its branch at its cage location.
///   Throws std::invalid_argument when vertex_branches does not have one entry per vertex.
/// The result has one row per vertex of `mesh`; method = options.method.
/// With options.basis it is the pose-basis table instead (the maps of the basis's directions;
/// harmonic: 2·dimension right-hand sides instead of n), and no coordinate table is held.
CoordinateTable build_coordinates(std::span<const Vec2> rest_cage, const RestMesh& mesh,
                                  const CoordinateOptions& options,
                                  std::span<const int> vertex_branches = {});

}  // namespace morphox
