#pragma once
/// Internal to renderer/trace: polishing the traced outline into the cage under the regions
/// of cage_regions.h (docs/tracing.md, "How", steps 5-8). Polygons are in cells until the
/// caller converts them, except split_to's (any unit).

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec2.h"
#include "renderer/trace/cage_regions.h"

namespace morphox::trace {

/// Simplifies the lattice outline so that no removed corner is farther than `distance` px from
/// its replacement edge; CGAL keeps the polygon simple while it removes corners (and keeps the
/// others where they are, on the lattice).
std::vector<Vec2> simplify(const std::vector<std::array<std::int64_t, 2>>& corners,
                           double distance);

/// Whether every required cell's centre is inside the cage: a check of the bounds the
/// construction guarantees (docs/tracing.md), cheap next to the rest.
bool contains_required(const std::vector<Vec2>& cage, const CellGrid& required);

/// Removes corners of edges shorter than `min_edge` cells where that keeps every promise,
/// first corner first, until no more can go: the simplification keeps such slivers at sharp
/// turns.
void merge_short_edges(std::vector<Vec2>& cage, const Regions& regions, double min_edge);

/// Splits the longest edge (the first of equals) at its midpoint until there are `n` vertices:
/// the polygon, and so every bound, is unchanged. False (and as many as could be) if that
/// would leave an edge shorter than `min_edge`.
bool split_to(std::vector<Vec2>& cage, int n, double min_edge);

}  // namespace morphox::trace
