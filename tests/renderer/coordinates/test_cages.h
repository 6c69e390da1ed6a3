#pragma once
// Test cages and small helpers shared by the coordinate tests (docs/math.md §6).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/polygon.h"
#include "morphox/vec2.h"
#include "renderer/mesh/rest_mesh.h"
#include "renderer/mesh/triangle_locator.h"

namespace morphox::coordinate_test {

using Cage = std::vector<Vec2>;

// CGAL's test polygon (test_mv_special_points): non-convex, reflex vertex (1,2), Area = +2.375.
inline const Cage kP7 = {{0, 0}, {1, 1}, {1.75, 0.5}, {1.75, 2.5}, {1, 2}, {0, 3}, {0.5, 1.5}};
inline const Cage kUnitSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

inline Cage reversed(const Cage& cage) {
  return Cage(cage.rbegin(), cage.rend());
}

// Reverses coordinate vectors computed for reversed(cage) back to the user order of `cage`.
inline std::vector<double> reversed(const std::vector<double>& values) {
  return std::vector<double>(values.rbegin(), values.rend());
}

inline double bbox_diameter(const Cage& cage) {
  const Box2 box = bounding_box(cage);
  return length(box.hi - box.lo);
}

// Crossing-number point-in-polygon; random test points are never on the boundary.
inline bool inside(const Cage& cage, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = cage.size() - 1; i < cage.size(); j = i++) {
    const Vec2 a = cage[i], b = cage[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      in = !in;
    }
  }
  return in;
}

inline double distance_to_boundary(const Cage& cage, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 a = cage[i], e = cage[(i + 1) % cage.size()] - a;
    const double t = std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
    d = std::min(d, length(p - (a + t * e)));
  }
  return d;
}

inline double sum(const std::vector<double>& values) {
  double s = 0.0;
  for (const double v : values) s += v;
  return s;
}

inline Vec2 combine(const Cage& cage, const std::vector<double>& lambda) {
  Vec2 p;
  for (std::size_t i = 0; i < cage.size(); ++i) p += lambda[i] * cage[i];
  return p;
}

inline double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

inline bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Star with alternating radii around a pixel-space centre (y down), `points` tips.
inline Cage star(int points, Vec2 centre, double r_outer, double r_inner, double phase) {
  Cage cage;
  for (int k = 0; k < 2 * points; ++k) {
    const double angle = phase + std::numbers::pi * k / points;
    const double r = k % 2 == 0 ? r_outer : r_inner;
    cage.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
  }
  return cage;
}

// Irregular 64-vertex star-ish cage filling a 1920×1080 canvas, like a render cage.
inline Cage render_cage() {
  Cage cage;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(0.75, 1.0);
  for (int k = 0; k < 64; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 64;
    const double r = (k % 4 == 1 ? 0.55 : 1.0) * jitter(rng);
    cage.push_back({960.0 + 940.0 * r * std::cos(angle), 540.0 + 520.0 * r * std::sin(angle)});
  }
  return cage;
}

struct CageShape {
  std::string name;
  Cage cage;
};

inline std::vector<CageShape> cage_shapes() {
  return {
      {"P7", kP7},
      {"UnitSquare", kUnitSquare},
      {"UShape", {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}},
      {"WeaklyConvexHexagon", {{0, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0, 1}, {0, 0.5}}},
      {"PixelStar16", star(8, {400, 300}, 300, 110, 0.3)},
      {"RenderCage64", render_cage()},
  };
}

// Uniform points in the bounding box of `cage` grown by half its size on each side, so that
// both the interior and the exterior are sampled.
inline std::vector<Vec2> random_points(const Cage& cage, int count, std::uint64_t seed) {
  double x0 = cage[0].x, x1 = cage[0].x, y0 = cage[0].y, y1 = cage[0].y;
  for (const Vec2 v : cage) {
    x0 = std::min(x0, v.x);
    x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y);
    y1 = std::max(y1, v.y);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(x0 - 0.5 * (x1 - x0), x1 + 0.5 * (x1 - x0));
  std::uniform_real_distribution<double> uy(y0 - 0.5 * (y1 - y0), y1 + 0.5 * (y1 - y0));
  std::vector<Vec2> points(count);
  for (Vec2& p : points) p = {ux(rng), uy(rng)};
  return points;
}

// "1.23e-15": measured errors for RecordProperty (std::to_string would print 0.000000).
inline std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", value);
  return text;
}

// Coordinates given at the mesh nodes, at p by point location + barycentric interpolation; zeros
// outside.
inline std::vector<double> evaluate(const RestMesh& mesh, const TriangleLocator& locator,
                                    const std::vector<double>& values, std::size_t n, Vec2 p) {
  std::vector<double> out(n, 0.0);
  const TriangleLocation location = locator.locate(p);
  if (location.triangle < 0) return out;
  const auto& tri = mesh.triangles[location.triangle];
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] += location.barycentric[k] * values[std::size_t(tri[k]) * n + i];
    }
  }
  return out;
}

}  // namespace morphox::coordinate_test
