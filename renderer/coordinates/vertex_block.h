#pragma once
/// Internal helper of the coordinate functions (not part of their public interface).

#include <cstddef>

#include "morphox/vec2.h"

namespace morphox::coordinates_detail {

/// x[k], y[k] = v_{base+k} − origin for k ≤ m, v_n being v_0 again (a block of m edges of the
/// closed polygon v_0 … v_{n−1}, both endpoints of each), as arrays a vectorised loop can read.
inline void vertex_block_minus(const Vec2* v, std::size_t n, std::size_t base, std::size_t m,
                               Vec2 origin, double* x, double* y) {
  for (std::size_t k = 0; k < m; ++k) {
    x[k] = v[base + k].x - origin.x;
    y[k] = v[base + k].y - origin.y;
  }
  const Vec2 last = v[base + m == n ? 0 : base + m];
  x[m] = last.x - origin.x;
  y[m] = last.y - origin.y;
}

}  // namespace morphox::coordinates_detail
