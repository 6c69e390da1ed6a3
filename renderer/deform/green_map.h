#pragma once
/// Green coordinates in the product (docs/math.md §3.3–§3.6): the partial-cage map, i.e. the Green
/// map inside the rest cage plus its analytic continuation through each open edge, the branch
/// each rest point belongs to, the mesh preparation that keeps the branches apart, and the
/// exact Jacobian the renderer uses for filter footprints.

#include <array>
#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

/// Branch of the partial-cage map: inside the rest cage, the Green map itself.
inline constexpr int kGreenInterior = -1;
/// Branch of the partial-cage map: outside the cage and beyond no open edge (transparent).
inline constexpr int kGreenNotDrawn = -2;
// Any other branch value j ≥ 0 is the continuation through open edge j (docs/math.md §3.5).

/// Branch of the rest point `eta`: kGreenInterior inside the cage (point_in_polygon), else the
/// lowest-indexed edge of `open_edges` whose exit region holds it (projection parameter
/// α₂ ∈ [0, 1] and distance β > 0 along the outward normal), else kGreenNotDrawn.
int green_branch(std::span<const Vec2> cage, std::span<const int> open_edges, Vec2 eta);

/// Coordinates (φ, ψ; n values each, user order) of branch `branch` at `eta`. A point on the cage
/// (`location.edge` ≥ 0, as recorded by the mesh) gets the interior limit whichever side of the
/// edge rounding put it on, and, for an open-edge branch j, the limit from outside across its own
/// edge (equal to the interior one on edge j itself). Off the cage, branch j adds the exact
/// representation of eta through edge j to the raw coordinates (green_extend_through_open_edge).
/// kGreenNotDrawn gives zeros (nothing is evaluated).
void green_branch_coordinates(std::span<const Vec2> cage, Vec2 eta, CageLocation location,
                              int branch, std::span<double> phi, std::span<double> psi);

/// s_j n'_j for every edge (user order): the rest edge-to-normal turn applied to the deformed
/// edge e'_j, divided by ℓ_j; linear in the pose. Computed once per frame: the deformed point is
/// then Σ φ_i pose_i + Σ ψ_j scaled_normals_j.
void green_scaled_normals(std::span<const Vec2> rest, std::span<const Vec2> pose,
                          std::span<Vec2> scaled_normals);

/// The exact partial-cage map of branch `branch` (not kGreenNotDrawn) at the rest point `eta`.
Vec2 green_map(std::span<const Vec2> rest, std::span<const Vec2> pose, int branch, Vec2 eta);

/// Row-major 2×2 Jacobian ∂F/∂η: {∂Fx/∂x, ∂Fx/∂y, ∂Fy/∂x, ∂Fy/∂y}.
using Jacobian2 = std::array<double, 4>;

/// The exact Jacobian of green_map at `eta`, from the complex derivative f'(η) (docs/math.md §3.6;
/// beyond open edge j plus the constant e'_j / e_j of the added similarity). It is always a
/// similarity [[a, −b], [b, a]] with a + i·b = f'; the renderer may call it per pixel or per
/// triangle (O(n), no allocation).
Jacobian2 green_jacobian(std::span<const Vec2> rest, std::span<const Vec2> pose, int branch,
                         Vec2 eta);

/// Branch of every mesh triangle: green_branch of its centroid (inside_cage decides the interior).
std::vector<int> green_triangle_branches(const RestMesh& mesh, std::span<const Vec2> cage,
                                         std::span<const int> open_edges);

/// Prepares a rest mesh (built with include_exterior) for the partial-cage map: a vertex shared
/// by triangles of different branches whose values differ there (e.g. on a closed edge next to
/// an open edge's region) is duplicated, one copy per branch, so each triangle interpolates its
/// own branch. Vertices on an open edge stay shared between the interior and that edge's branch
/// (the map is continuous there), so no seam can open along an open edge. Returns the branch of
/// every vertex of the result (kGreenNotDrawn for vertices of undrawn triangles only).
std::vector<int> split_green_branches(RestMesh& mesh, std::span<const Vec2> cage,
                                      std::span<const int> open_edges);

}  // namespace morphox
