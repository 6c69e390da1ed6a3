#pragma once
/// Mean value coordinates (Floater 2003; Hormann & Floater 2006), robust O(n) form
/// (MATH.md §1.2: tangent half-angle chosen per edge by the sign of D_i).

#include <span>

#include "scene/vec2.h"

namespace morphox {

/// Mean value coordinates of point `x` with respect to the closed polygon `cage`.
/// - cage: n ≥ 3 vertices of a simple polygon, either orientation, any convexity.
/// - x: any point of the plane (inside, outside, on the boundary).
/// - out: n values, λ_i in the cage's vertex order; Σλ_i = 1 and Σλ_i v_i = x.
/// Exact Lagrange values at vertices; linear along edges. Throws std::invalid_argument if
/// out.size() != cage.size() or n < 3 (checked in release builds too).
void mean_value_coordinates(std::span<const Vec2> cage, Vec2 x, std::span<double> out);

}  // namespace morphox
