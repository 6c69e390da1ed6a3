#pragma once
/// Internal helper of the mean value functions (not part of their public interface): the
/// lengths and tangent half-angles of a block of consecutive cage edges seen from a point, in
/// the branch-free form that the compiler vectorises (docs/math.md §1.2).

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace morphox::coordinates_detail {

/// x is on edge i when D_i < 0 and |A_i| ≤ ε_e·r_i·r_{i+1}, i.e. |sin α_i| ≤ ε_e (docs/math.md
/// §1.2). Relative, hence scale invariant; with the branch form this snap only avoids ÷0 and
/// moves results by < 1e-15.
inline constexpr double kEdgeSine = 8.0 * 0x1p-53;

/// x is at vertex i when r_i ≤ ε_v·r_{i±1}. Any ε_v below u changes λ by less than rounding;
/// 1e-250 keeps 1/r_i (and so the weights, t_i ≤ 2/ε_e) far from overflow.
inline constexpr double kVertexRatio = 1e-250;

/// From the vertices s_k = v_k − x, k = 0 … m (sx, sy), writes r[k] = |s_k| and, for the edges
/// k = 0 … m − 1, t[k] = tan(α_k/2) (A/(rr' + D) where D ≥ 0, else (rr' − D)/A). Returns
/// nonzero where the point is on an edge or at a vertex, or a squared length leaves the normal
/// range: the caller then takes its edge-by-edge path.
inline long edge_tangents(const double* sx, const double* sy, std::size_t m, double* r, double* t) {
  long special = 0;
  for (std::size_t k = 0; k <= m; ++k) {
    const double q = sx[k] * sx[k] + sy[k] * sy[k];
    // robust_length's normal range (NaN fails both tests too).
    special |= long(!(q > 1e-290)) | long(!(q < 1e290));
    r[k] = std::sqrt(q);
  }
  for (std::size_t k = 0; k < m; ++k) {
    const double a = sx[k] * sy[k + 1] - sy[k] * sx[k + 1];
    const double d = sx[k] * sx[k + 1] + sy[k] * sy[k + 1];
    const double rr = r[k] * r[k + 1];
    // At a vertex (r ≤ ε_v·r') or on the edge (D < 0 and |A| ≤ ε_e·r r').
    const double vertex = std::min(r[k], r[k + 1]) - kVertexRatio * std::max(r[k], r[k + 1]);
    const double edge = std::max(d, std::abs(a) - kEdgeSine * rr);
    special |= long(vertex <= 0.0) | long(edge <= 0.0);
    const double numerator = d < 0.0 ? rr - d : a;
    const double denominator = d < 0.0 ? a : rr + d;
    t[k] = numerator / denominator;
  }
  return special;
}

}  // namespace morphox::coordinates_detail
