#pragma once
/// Small point-set geometry shared by the mesher, the coordinates and the tools: axis-aligned
/// bounding boxes and point-to-segment distance. (Polygon predicates and signed_area are in
/// polygon.h.)

#include <span>

#include "morphox/vec2.h"

namespace morphox {

/// An axis-aligned box [lo, hi].
struct Box2 {
  Vec2 lo;
  Vec2 hi;
};

/// The smallest box holding `start` and every point of `points` (`start` when there are none).
/// Coordinates combine with std::min / std::max, so a NaN point coordinate is ignored when it
/// is not the first value seen.
Box2 bounding_box(std::span<const Vec2> points, Box2 start);

/// The smallest box holding every point of `points`, which must not be empty.
Box2 bounding_box(std::span<const Vec2> points);

/// Euclidean distance from p to the segment a–b (to a when a = b).
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

/// Its square, without the square root (for nearest-segment searches).
double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace morphox
