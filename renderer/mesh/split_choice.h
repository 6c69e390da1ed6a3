#pragma once
// Internal to renderer/mesh: the choose step of the a-posteriori refinement — which edges of
// the listed triangles are split at their midpoints.

#include <array>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/mesh/interpolation_error.h"

namespace morphox::mesh_detail {

struct SplitRule {
  double spacing = 0.0;    ///< every edge longer than this is split
  double tolerance = 0.0;  ///< a triangle fails where an interpolation error exceeds this
  double min_split = 0.0;  ///< the error criterion splits only edges longer than this
};

/// An edge to split, by its vertex ids, in the order of the triangle that chose it.
struct EdgeSplit {
  int a = 0, b = 0;
};

/// For each triangle in order (edge i joins t[(i + 1) % 3] and t[(i + 2) % 3]): its edges
/// longer than rule.spacing; if none, and it has errors (errors[k]; errors may be empty: none
/// checked), each edge whose midpoint error exceeds the tolerance, if longer than min_split;
/// and if it fails (an edge midpoint or its centroid) but none of those could be split, its
/// longest edge, if longer than min_split (the first of equally long ones). Each edge is
/// listed once, where first chosen.
std::vector<EdgeSplit> choose_splits(std::span<const Vec2> positions,
                                     std::span<const std::array<int, 3>> faces,
                                     std::span<const std::optional<FaceErrors>> errors,
                                     const SplitRule& rule);

}  // namespace morphox::mesh_detail
