#include "core/polygon.h"

#include <algorithm>
#include <cstddef>

namespace morphox {
namespace {

// Orientation of c relative to the line a→b: > 0 left, < 0 right, 0 collinear. With integer or
// short-decimal pixel coordinates (what scene files hold) this product is exact in double.
double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// p is collinear with segment [a, b]: is it inside the segment's bounding box?
bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Closed segments [a, b] and [c, d] share at least one point.
bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  int o1 = sign(orient(a, b, c));
  int o2 = sign(orient(a, b, d));
  int o3 = sign(orient(c, d, a));
  int o4 = sign(orient(c, d, b));
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

}  // namespace

double signed_area(std::span<const Vec2> polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t j = 0; j < n; ++j) twice += cross(polygon[j], polygon[(j + 1) % n]);
  return 0.5 * twice;
}

std::optional<PolygonDefect> find_polygon_defect(std::span<const Vec2> polygon) {
  using Kind = PolygonDefect::Kind;
  const int n = int(polygon.size());
  if (n < 3) return PolygonDefect{Kind::too_few_vertices, {0, 0}};
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) return PolygonDefect{Kind::repeated_vertex, {i, j}};
    }
  }
  for (int i = 0; i < n; ++i) {
    Vec2 a = polygon[i];
    Vec2 b = polygon[(i + 1) % n];
    for (int j = i + 1; j < n; ++j) {
      Vec2 c = polygon[j];
      Vec2 d = polygon[(j + 1) % n];
      const bool j_follows_i = j == i + 1;
      const bool i_follows_j = i == 0 && j == n - 1;
      if (j_follows_i || i_follows_j) {
        // Adjacent edges share one vertex; they overlap only if they are collinear and the
        // polygon folds back on itself at that vertex.
        Vec2 shared = j_follows_i ? b : a;
        Vec2 p = j_follows_i ? a : b;
        Vec2 q = j_follows_i ? d : c;
        if (orient(p, shared, q) == 0.0 && dot(p - shared, q - shared) > 0.0) {
          return PolygonDefect{Kind::edges_touch, {i, j}};
        }
        continue;
      }
      if (segments_touch(a, b, c, d)) return PolygonDefect{Kind::edges_touch, {i, j}};
    }
  }
  if (signed_area(polygon) == 0.0) return PolygonDefect{Kind::zero_area, {0, 0}};
  return std::nullopt;
}

bool is_simple_polygon(std::span<const Vec2> polygon) {
  return !find_polygon_defect(polygon).has_value();
}

bool point_in_polygon(std::span<const Vec2> polygon, Vec2 p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    Vec2 a = polygon[i];
    Vec2 b = polygon[j];
    // Half-open rule on y so a vertex at the ray's height is counted once.
    if ((a.y > p.y) != (b.y > p.y)) {
      double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace morphox
