#include "renderer/coordinates/mean_value.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "core/ordered_sum.h"
#include "core/vector_clones.h"
#include "renderer/coordinates/mean_value_block.h"
#include "renderer/coordinates/robust_length.h"
#include "renderer/coordinates/vertex_block.h"

namespace morphox {
namespace {

using coordinates_detail::kEdgeSine;
using coordinates_detail::kVertexRatio;
using coordinates_detail::robust_length;

void check_sizes(std::span<const Vec2> cage, Vec2 x, std::span<double> out) {
  if (cage.size() < 3) throw std::invalid_argument("mean value coordinates: cage needs n >= 3");
  if (out.size() != cage.size()) {
    throw std::invalid_argument("mean value coordinates: out.size() != cage.size()");
  }
  if (!std::isfinite(x.x) || !std::isfinite(x.y)) {
    throw std::invalid_argument("mean value coordinates: query point is not finite");
  }
}

[[noreturn]] void throw_not_finite() {
  throw std::invalid_argument("mean value coordinates: cage vertex is not finite");
}

void set_vertex(std::span<double> out, std::size_t i) {
  std::fill(out.begin(), out.end(), 0.0);
  out[i] = 1.0;
}

// Hormann–Floater boundary rule: 1-D linear interpolation between v_i and v_j by distances.
void set_edge(std::span<double> out, std::size_t i, std::size_t j, double r_i, double r_j) {
  std::fill(out.begin(), out.end(), 0.0);
  const double r_sum = r_i + r_j;
  out[i] = r_j / r_sum;
  out[j] = r_i / r_sum;
}

// Writes the weights w_i into `out` and returns W = Σw_i, or writes the boundary coordinates
// and returns +∞. One pass over the edges, no scratch: w_i needs t_{i−1} (carried) and t_i;
// w_0 is completed after the last edge.

// The reference form, edge by edge: handles every case, and is what the blocked form below
// falls back to when a point is on the boundary or a length leaves the normal range.
double weights_edge_by_edge(std::span<const Vec2> cage, Vec2 x, std::span<double> out) {
  const std::size_t n = cage.size();
  const Vec2 s_first = cage[0] - x;
  const double r_first = robust_length(s_first);
  if (!std::isfinite(r_first)) throw_not_finite();

  Vec2 s_cur = s_first;
  double r_cur = r_first;
  double t_first = 0.0;
  double t_prev = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = i + 1 == n ? 0 : i + 1;
    const Vec2 s_next = next == 0 ? s_first : cage[next] - x;
    const double r_next = next == 0 ? r_first : robust_length(s_next);
    if (!std::isfinite(r_next)) throw_not_finite();
    // Both endpoints are tested before anything divides by r_cur or r_next.
    if (r_cur <= kVertexRatio * r_next) {
      set_vertex(out, i);
      return std::numeric_limits<double>::infinity();
    }
    if (r_next <= kVertexRatio * r_cur) {
      set_vertex(out, next);
      return std::numeric_limits<double>::infinity();
    }

    const double a = cross(s_cur, s_next);
    const double d = dot(s_cur, s_next);
    const double rr = r_cur * r_next;
    double t;
    if (d >= 0.0) {
      // tan(α/2) = A / (r r' + D): denominator ≥ r r', no cancellation. A = 0 on the extension
      // of an edge gives exactly 0, no special case needed.
      t = a / (rr + d);
    } else {
      if (std::abs(a) <= kEdgeSine * rr) {
        set_edge(out, i, next, r_cur, r_next);
        return std::numeric_limits<double>::infinity();
      }
      // tan(α/2) = (r r' − D) / A: numerator ≥ r r', no cancellation as α → ±π.
      t = (rr - d) / a;
    }

    if (i == 0) {
      t_first = t;
    } else {
      out[i] = (t_prev + t) / r_cur;
    }
    t_prev = t;
    s_cur = s_next;
    r_cur = r_next;
  }
  out[0] = (t_prev + t_first) / r_first;

  return ordered_sum(out);
}

// The same arithmetic as weights_edge_by_edge, operation for operation, in blocks of kBlock
// vertices laid out as arrays so that the compiler vectorises each pass (lengths, tangents,
// weights). The branch on sign(D_i) becomes a select; the boundary and range tests become one
// flag. Returns false (out unspecified) where the edge-by-edge form must decide instead.
constexpr std::size_t kBlock = 64;
constexpr std::size_t kBlockedFrom = 24;

MORPHOX_VECTOR_CLONES
bool weights_blocked(std::span<const Vec2> cage, Vec2 x, std::span<double> out, double& w_sum) {
  const std::size_t n = cage.size();
  const Vec2* c = cage.data();
  double sx[kBlock + 1], sy[kBlock + 1], r[kBlock + 1];
  double t[kBlock + 1];  // t[k + 1]: edge base + k; t[0]: the edge before the block
  long special = 0;
  double t_first = 0.0, r_first = 0.0;
  t[0] = 0.0;
  for (std::size_t base = 0; base < n; base += kBlock) {
    const std::size_t m = std::min(kBlock, n - base);
    coordinates_detail::vertex_block_minus(c, n, base, m, x, sx, sy);
    special |= coordinates_detail::edge_tangents(sx, sy, m, r, t + 1);
    if (base == 0) {
      t_first = t[1];
      r_first = r[0];
    }
    for (std::size_t k = base == 0 ? 1 : 0; k < m; ++k) out[base + k] = (t[k] + t[k + 1]) / r[k];
    t[0] = t[m];
  }
  if (special) return false;
  out[0] = (t[0] + t_first) / r_first;
  w_sum = ordered_sum(out);
  return true;
}

// Division rather than multiplication by 1/W: one rounding per coordinate.
MORPHOX_VECTOR_CLONES
void normalise(std::span<double> w, double w_sum) {
  for (double& v : w) v /= w_sum;
}

double weights_or_boundary(std::span<const Vec2> cage, Vec2 x, std::span<double> out) {
  // Small cages: the blocked passes' fixed cost outweighs what they save.
  double w_sum = 0.0;
  if (cage.size() >= kBlockedFrom && weights_blocked(cage, x, out, w_sum)) return w_sum;
  return weights_edge_by_edge(cage, x, out);
}

}  // namespace

double coordinates_detail::mean_value_weights_edge_by_edge(std::span<const Vec2> cage, Vec2 x,
                                                           std::span<double> out) {
  return weights_edge_by_edge(cage, x, out);
}

double mean_value_weights(std::span<const Vec2> cage, Vec2 x, std::span<double> out) {
  check_sizes(cage, x, out);
  return weights_or_boundary(cage, x, out);
}

void mean_value_coordinates(std::span<const Vec2> cage, Vec2 x, std::span<double> out) {
  check_sizes(cage, x, out);
  const double w_sum = weights_or_boundary(cage, x, out);
  if (std::isinf(w_sum)) return;  // boundary coordinates already written
  normalise(out, w_sum);
}

}  // namespace morphox
