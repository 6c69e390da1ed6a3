#pragma once
/// Internal to renderer/trace: polishing the traced outline into the cage under the regions
/// of cage_regions.h (docs/tracing.md, "How", steps 6-8): simplify and contains_required
/// work in cells, the rest in pixels.

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "morphox/vec2.h"
#include "renderer/trace/cage_regions.h"

namespace morphox::trace {

/// Simplifies the lattice outline so that no removed corner is farther than `distance` px from
/// its replacement edge, keeping the polygon simple (and the kept corners where they are, on
/// the lattice): CGAL's Polyline_simplification_2 (Squared_distance_cost,
/// Stop_above_cost_threshold), the same corners removed in the same order, in O(n log n) for
/// n corners without its constrained triangulation.
std::vector<Vec2> simplify(const std::vector<std::array<std::int64_t, 2>>& corners,
                           double distance);
/// The same through CGAL itself (the reference the tests compare simplify with).
std::vector<Vec2> simplify_with_cgal(const std::vector<std::array<std::int64_t, 2>>& corners,
                                     double distance);

/// Whether every required cell's centre is inside the cage: a check of the bounds the
/// construction guarantees (docs/tracing.md), cheap next to the rest.
bool contains_required(const std::vector<Vec2>& cage, const RunGrid& required);

/// What polishing keeps, in pixels (docs/tracing.md, "Bounds"): every visible pixel's square
/// and every bridge's centre line at least `margin` inside the cage, and every point of the
/// cage within `reach` of a visible pixel or `reach` + 1 px of a bridge's line (closeness is
/// not promised along bridges). Only rim pixels are looked at: a shape has one wherever
/// a path from outside reaches it, and the nearest visible point of an outside point is on one.
class CageBounds {
 public:
  CageBounds(const PixelMask& mask, std::vector<std::array<Vec2, 2>> bridge_lines, double margin,
             double reach);
  /// The same with the mask's rim pixels already found (rim_of(mask.runs)), to be shared by
  /// the bounds of several tolerances.
  CageBounds(std::shared_ptr<const RunGrid> rim, std::vector<std::array<Vec2, 2>> bridge_lines,
             double margin, double reach);
  /// Segment a-b keeps the margin (and touches no visible pixel, also when the margin is 0).
  bool clear(Vec2 a, Vec2 b) const;
  /// Every point of a-b is within the reach: certified by steps along it (the distance to the
  /// nearest obstacle is 1-Lipschitz); false also where certifying would take tiny steps.
  bool close(Vec2 a, Vec2 b) const;
  /// No rim pixel's centre is inside the closed `loop` (even-odd rule).
  bool encloses_no_pixel(std::span<const Vec2> loop) const;

 private:
  double nearest(Vec2 p) const;  // distance to the nearest obstacle (more than reach: any)
  template <typename Visit>
  bool all_rim_in(double x0, double y0, double x1, double y1, Visit visit) const;

  std::shared_ptr<const RunGrid> rim_;  // image pixels
  std::vector<std::array<Vec2, 2>> bridge_lines_;
  double margin_ = 0.0;
  double reach_ = 0.0;
};

/// Makes every edge of `cage` (pixels) at least `min_edge` long where the bounds allow, edge
/// by edge in order until none changes: an end of a short edge is removed, or else both ends
/// are replaced by one point of the `lattice` (px) near the edge's midpoint, nearest first.
/// Each step checks every promise exactly (CageBounds, and no edge meets another), so the
/// cage stays simple, contains what it contained and stays within the reach. Each step costs
/// the edges near it (a grid of them), not the whole cage.
void merge_short_edges(std::vector<Vec2>& cage, const CageBounds& bounds, double min_edge,
                       double lattice);

/// Rotates `cage` to start at its topmost-leftmost vertex.
void start_at_top_left(std::vector<Vec2>& cage);

/// Splits the longest edge (the first of equals) at its midpoint until there are `n` vertices:
/// the polygon, and so every bound, is unchanged. False (and as many as could be) if that
/// would leave an edge shorter than `min_edge`.
bool split_to(std::vector<Vec2>& cage, int n, double min_edge);

}  // namespace morphox::trace
