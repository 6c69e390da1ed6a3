#pragma once
/// The rest-domain triangle mesh: a constrained Delaunay triangulation (CGAL) whose
/// constraints are the cage edges, refined to a spacing and to a coordinate-interpolation
/// tolerance. The same mesh serves rendering and the harmonic FEM solve.
///
/// How it is built (renderer/mesh/): an a-priori size field (graded towards the cage vertices;
/// with `coordinates`, also predicted from their second derivatives on a coarse grid) places
/// points deterministically — along every cage edge, recording each point's CageLocation, and
/// on a nested equilateral lattice elsewhere — which go into the triangulation in one batch.
/// Then rounds of an a-posteriori check evaluate the interpolation error of every new triangle
/// in parallel and split the edges of the failing ones at their midpoints, in one batch per
/// round, until every triangle passes. Last, the vertices and triangles are renumbered in
/// Z-order of their positions. (Files: size_field, mesh_seeding, interpolation_error — the
/// evaluate step —, split_choice — the choose step —, spatial_order; rest_mesh.cpp drives the
/// CGAL triangulation.)

#include <array>
#include <atomic>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/settings.h"
#include "morphox/vec2.h"

namespace morphox {

/// Where a mesh vertex sits on the cage: edge j = v_j → v_{j+1} (user order) at parameter
/// t ∈ [0, 1) (t = 0 is the cage vertex j itself). edge = -1: not on the cage.
struct CageLocation {
  int edge = -1;
  double t = 0.0;
};

struct RestMesh {
  /// Pixel space. The first cage.size() entries are the cage vertices, in user order, at their
  /// exact input coordinates; the rest follow in a deterministic order.
  std::vector<Vec2> vertices;
  /// Vertex indices; each triangle has cross(b − a, c − a) > 0 in pixel space.
  std::vector<std::array<int, 3>> triangles;
  /// Per vertex: its place on the cage, recorded at insertion (never re-found by tolerance).
  std::vector<CageLocation> cage_location;
  /// Per triangle: true if it lies inside the rest cage.
  std::vector<bool> inside_cage;
};

/// Evaluates n coordinates at a point (used to drive error-based refinement).
using CoordinateFunction = std::function<void(Vec2, std::span<double>)>;

/// The scene's mesh settings (morphox/settings.h, where their defaults are) and what else the
/// mesher needs. From MeshSettings:
/// - spacing: the longest edge allowed anywhere, pixels (> 0);
/// - tolerance: with `coordinates` set, refine until Σ_i |c_i(p) − I_h c_i(p)| ≤ tolerance at
///   each triangle's edge midpoints and centroid (docs/math.md §4.2);
/// - map_tolerance: with `poses`, the bound on the map error at the checked points, output pixels.
struct MeshOptions : MeshSettings {
  /// Smallest edge the refinement may create, pixels (stops refinement at singular corners).
  double min_spacing = 0.05;
  /// Mesh the rectangle [domain_min, domain_max] around the cage as well (cage edges remain
  /// constraints); false = the cage interior only.
  bool include_exterior = false;
  Vec2 domain_min{0.0, 0.0};
  Vec2 domain_max{0.0, 0.0};
  /// Optional: the coordinates whose interpolation error drives refinement.
  CoordinateFunction coordinates;
  /// Optional, with `coordinates`: the deformed cages (user order, pixels) the mesh is refined
  /// for. Then the criterion is the error of the piecewise-linear map itself,
  /// max_p |F_p − I_h F_p| ≤ map_tolerance pixels with F_p = Σ_i c_i pose_p,i, and `tolerance`
  /// is used only for the harmonic singular-vertex grading (docs/math.md §4.2). Empty = the
  /// pose-independent coordinate criterion above.
  std::vector<std::vector<Vec2>> poses;
  /// Optional, with `poses`: evaluates the maps of all poses at a point at once, out[2p] and
  /// out[2p + 1] = (x, y) of F_p = Σ_i c_i pose_p,i, in place of the n coordinates and the dot
  /// products (MeanValueMaps: a far-field expansion, several times faster on large cages).
  /// It may differ from the exact maps by at most pose_map_error pixels; the check then
  /// holds the measured error to map_tolerance − 2·pose_map_error, so that the exact map's
  /// error stays within map_tolerance.
  CoordinateFunction pose_maps;
  double pose_map_error = 0.0;
  /// Most vertices the mesh may get (0 = no limit): the build stops as soon as its seeds or a
  /// refinement round would exceed it, before the memory is spent (build_rest_mesh_within).
  std::size_t max_vertices = 0;
  /// With `coordinates`: after meshing to the a-priori sizes, split triangles until the
  /// criterion holds at their edge midpoints and centroids. false = the a-priori sizes alone
  /// (harmonic scenes: there the mean value coordinates only stand in for the harmonic ones,
  /// whose corner singularities grade_singular_vertices sizes for).
  bool refine_a_posteriori = true;
  /// Harmonic FEM: a graded mesh around the vertices where the solution is singular —
  /// reflex ones and obtuse convex ones (interior angle between π/2 and π).
  bool grade_singular_vertices = true;
  /// With `coordinates` and grade_singular_vertices: false = do not apply the coordinate
  /// criterion near convex vertices sharper than 60° (harmonic scenes: harmonic coordinates
  /// are smooth there while the mean value ones that drive the check are not).
  bool check_sharp_vertices = true;
  /// Set from any thread to stop the build (core/cancel.h): polled between its steps and within
  /// each every few milliseconds of work; the build then throws Cancelled. Only CGAL's
  /// insertion of the seeds into the triangulation runs to its end first.
  const std::atomic<bool>* cancel = nullptr;
  /// Called on the calling thread as each step of the build starts: "size field", "seeds",
  /// "triangulation", "refinement round N", "numbering" (progress display; not part of the
  /// result, nor of the cache key).
  std::function<void(std::string_view)> on_step;
};

/// Thrown by build_rest_mesh when the mesh would exceed MeshOptions::max_vertices.
struct MeshTooLarge : std::runtime_error {
  MeshTooLarge(std::size_t needed, std::size_t limit)
      : std::runtime_error("the mesh needs more than " + std::to_string(limit) + " vertices"),
        vertices(needed) {}
  std::size_t vertices;  ///< vertices when the build stopped (a lower bound of what it needs)
};

/// Per cage vertex i, the largest over the poses of |d_i − (w d_{i−1} + (1 − w) d_{i+1})|, where
/// d_j = pose_j − G(cage_j) is the displacement beyond the least-squares affine map G of the whole
/// cage onto the pose and w the arc-length weight of i between its neighbours: how far the pose
/// bends the cage at i (0 for affine poses and for displacements linear along the cage). Sizes
/// the mesh next to the vertex for the map criterion.
std::vector<double> local_displacements(std::span<const Vec2> cage,
                                        std::span<const std::vector<Vec2>> poses);

/// Builds the mesh. cage: simple polygon, either orientation, user order.
/// Every interior edge of the result is locally Delaunay (cot weights ≥ 0) except across
/// constraint edges. Throws std::invalid_argument on bad options (checked in release builds),
/// MeshTooLarge when the mesh would exceed options.max_vertices, Cancelled once
/// options.cancel is set.
RestMesh build_rest_mesh(std::span<const Vec2> cage, const MeshOptions& options);

/// What build_rest_mesh_within built: the mesh, or, when it would exceed
/// MeshOptions::max_vertices, nothing and the vertices it had when it stopped (a lower bound of
/// what it needs).
struct RestMeshBuild {
  std::optional<RestMesh> mesh;
  std::size_t vertices_needed = 0;  ///< set when `mesh` is not
};

/// build_rest_mesh for a caller that handles the vertex budget itself (prepare_scene: the
/// budget is the memory limit's share of the mesh): over budget is a result, not an error.
RestMeshBuild build_rest_mesh_within(std::span<const Vec2> cage, const MeshOptions& options);

}  // namespace morphox
