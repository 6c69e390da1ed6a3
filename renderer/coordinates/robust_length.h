#pragma once
/// Internal helper of the coordinate functions (not part of their public interface).

#include <cmath>

#include "morphox/vec2.h"

namespace morphox::coordinates_detail {

/// |s| without underflow or overflow. sqrt(x²+y²) is several times faster than std::hypot and
/// accurate to about one ulp while the squared length is a normal number; std::hypot covers
/// |s| < 1e-145 (where the square underflows, e.g. points 1e-300 from a vertex) and |s| > 1e145.
inline double robust_length(Vec2 s) {
  const double q = s.x * s.x + s.y * s.y;
  if (q > 1e-290 && q < 1e290) return std::sqrt(q);
  return std::hypot(s.x, s.y);
}

}  // namespace morphox::coordinates_detail
