#pragma once
// Polygons shared by the scene tests.

#include <cmath>
#include <numbers>
#include <vector>

#include "morphox/vec2.h"

namespace morphox::testing {

/// A star with `points` tips: 2·points vertices alternating between the two radii.
inline std::vector<Vec2> star(int points, Vec2 center, double outer, double inner) {
  std::vector<Vec2> v;
  for (int i = 0; i < 2 * points; ++i) {
    const double a = std::numbers::pi * i / points;
    const double r = i % 2 == 0 ? outer : inner;
    v.push_back({center.x + r * std::cos(a), center.y + r * std::sin(a)});
  }
  return v;
}

}  // namespace morphox::testing
