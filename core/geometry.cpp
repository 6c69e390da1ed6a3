#include "core/geometry.h"

#include <algorithm>
#include <stdexcept>

namespace morphox {

Box2 bounding_box(std::span<const Vec2> points, Box2 start) {
  Vec2 lo = start.lo, hi = start.hi;
  for (const Vec2 v : points) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  return {lo, hi};
}

Box2 bounding_box(std::span<const Vec2> points) {
  if (points.empty()) throw std::invalid_argument("bounding_box: no points");
  return bounding_box(points, Box2{points[0], points[0]});
}

namespace {

// The point of segment a–b nearest to p (a when a = b).
Vec2 nearest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return a + t * d;
}

}  // namespace

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  return length(p - nearest_on_segment(p, a, b));
}

double squared_distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = p - nearest_on_segment(p, a, b);
  return dot(e, e);
}

}  // namespace morphox
