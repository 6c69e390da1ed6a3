#pragma once
/// Mean value coordinates (Floater 2003; Hormann & Floater 2006), robust O(n) form
/// (docs/math.md §1.2: tangent half-angle chosen per edge by the sign of D_i).

#include <span>

#include "morphox/vec2.h"

namespace morphox {

/// Mean value coordinates of point `x` with respect to the closed polygon `cage`.
/// - cage: n ≥ 3 vertices of a simple polygon, either orientation, any convexity.
/// - x: any point of the plane (inside, outside, on the boundary).
/// - out: n values, λ_i in the cage's vertex order; Σλ_i = 1 and Σλ_i v_i = x.
/// Exact Lagrange values at vertices; linear along edges. Throws std::invalid_argument if
/// out.size() != cage.size(), n < 3, or x or a vertex is not finite (checked in release
/// builds too). No heap allocation; safe to call concurrently.
void mean_value_coordinates(std::span<const Vec2> cage, Vec2 x, std::span<double> out);

/// Unnormalised mean value weights w_i = (t_{i−1} + t_i) / r_i of docs/math.md §1.1, so that
/// λ_i = w_i / W. Same inputs, conventions and exceptions as mean_value_coordinates.
/// - out: n values w_i in the cage's vertex order.
/// - returns W = Σ w_i: W > 0 inside and W < 0 outside when the cage has signed area > 0
///   (both signs swap for the other orientation; λ does not change).
/// On the boundary (x at a vertex or on an edge, within the §1.2 tolerances) the weights are
/// unbounded: `out` then receives the boundary coordinates (Lagrange / edge-linear) and the
/// function returns +infinity.
double mean_value_weights(std::span<const Vec2> cage, Vec2 x, std::span<double> out);

namespace coordinates_detail {
/// The edge-by-edge form of mean_value_weights (same contract, no input checks), which it uses
/// for cages under 24 vertices and wherever its vectorised blocked form meets a boundary point
/// or a length outside the normal range. Exposed so that tests can hold the two forms to the
/// same bits.
double mean_value_weights_edge_by_edge(std::span<const Vec2> cage, Vec2 x, std::span<double> out);
}  // namespace coordinates_detail

}  // namespace morphox
