#pragma once
/// Small polygon predicates shared by validation and rendering.

#include <span>

#include "scene/vec2.h"

namespace morphox {

/// ½ Σ cross(v_j, v_{j+1}). Positive = counter-clockwise in the computing frame
/// (which looks clockwise on screen in y-down pixel space).
double signed_area(std::span<const Vec2> polygon);

/// True when no two non-adjacent edges touch and no adjacent edges overlap,
/// and the polygon has ≥ 3 vertices with non-zero area.
bool is_simple_polygon(std::span<const Vec2> polygon);

/// Even-odd point-in-polygon test (points on the boundary may go either way).
bool point_in_polygon(std::span<const Vec2> polygon, Vec2 p);

}  // namespace morphox
