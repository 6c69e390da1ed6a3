#pragma once
/// Small polygon predicates shared by validation and rendering.

#include <array>
#include <optional>
#include <span>

#include "morphox/vec2.h"

namespace morphox {

/// ½ Σ cross(v_j, v_{j+1}). Positive = counter-clockwise in the computing frame
/// (which looks clockwise on screen in y-down pixel space).
double signed_area(std::span<const Vec2> polygon);

/// True when no two non-adjacent edges touch and no adjacent edges overlap,
/// and the polygon has ≥ 3 vertices with non-zero area.
bool is_simple_polygon(std::span<const Vec2> polygon);

/// Even-odd point-in-polygon test (points on the boundary may go either way).
bool point_in_polygon(std::span<const Vec2> polygon, Vec2 p);

/// Why a polygon is not simple, for error messages. Edge j runs v_j → v_{j+1}.
struct PolygonDefect {
  enum class Kind { too_few_vertices, repeated_vertex, zero_area, edges_touch };
  Kind kind = Kind::too_few_vertices;
  /// repeated_vertex: the two vertex indices; edges_touch: the two edge indices (first < second).
  std::array<int, 2> indices{0, 0};
};

/// The first defect found (in the order: vertex count, repeated vertices, touching or
/// overlapping edges, zero area), or nothing for a simple polygon. O(n²).
std::optional<PolygonDefect> find_polygon_defect(std::span<const Vec2> polygon);

}  // namespace morphox
