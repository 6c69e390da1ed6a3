#include "renderer/coordinates/green_raw.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

#include "core/vector_clones.h"
#include "renderer/coordinates/vertex_block.h"

namespace morphox::coordinates_detail {
namespace {

constexpr double kInvTwoPi = 0.5 * std::numbers::inv_pi;
constexpr double kInvFourPi = 0.25 * std::numbers::inv_pi;

// Squared lengths in (kTiny, kHuge) have an accurate ln directly; outside, the edge-by-edge
// form takes ln|s| through std::hypot (the square under- or overflows).
constexpr double kTiny = 1e-290;
constexpr double kHuge = 1e290;

// Edge a = c − b seen from η (b, c: its endpoints p, q minus η, in the CCW-normalised
// direction), up to the transcendental functions. Both forms call this and edge_terms with the
// same arguments, so they do the same IEEE operations (the file is built without FMA
// contraction).
struct EdgeSetup {
  double ba;      // cross(b, a), exact zero as +0 (so α = +π on the segment, the interior limit)
  double dot_bc;  // α = atan2(ba, b·c), the signed subtended angle
  double ratio_arg;  // x with L10 = ln(1 + x) when near_one (else 0), see edge_terms
  double near_one;   // 1 or 0 (a double, so that the blocked passes stay in one type)
  double ab;         // a·b
};

// log_qb, log_qc: ln|b|², ln|c|²; qb = |b|² as b.x² + b.y².
inline EdgeSetup edge_setup(double ax, double ay, double bx, double by, double cx, double cy,
                            double qb, double log_qb, double log_qc) {
  // BA = cross(b, a) = cross(c, a) = |a| × signed distance of η from the edge line, taken with
  // the shorter of b, c: next to an endpoint that vector is exact and tiny, and the other one
  // would cancel. Far from the edge both are relative-accurate, unlike cross(b, c) with c ≈ b.
  const double ba = log_qc < log_qb ? cx * ay - cy * ax : bx * ay - by * ax;
  // Near ratio 1 (η far from the edge) L10 = ln(1 + x), x = (|c|² − |b|²)/|b|² with
  // |c|² − |b|² = a·(b + c): no cancellation of two nearly equal logs. Otherwise the difference
  // of the per-vertex logs, which (unlike |b|²) cannot underflow next to a vertex.
  const double diff = ax * (bx + cx) + ay * (by + cy);
  const bool near_one = std::abs(diff) < 0.5 * qb;
  return {ba == 0.0 ? 0.0 : ba, bx * cx + by * cy, near_one ? diff / qb : 0.0, near_one ? 1.0 : 0.0,
          ax * bx + ay * by};
}

// ln(1 + x) for |x| < 1/2 from ln u, u = 1 + x rounded (Goldberg, "What every computer scientist
// should know about floating-point arithmetic", thm. 4): u − 1 is exact, and x/(u − 1) corrects
// the rounding of u to a few ulp. One plain ln instead of SLEEF's slower double-double log1p.
inline double log1p_from_log(double x, double u, double log_u) {
  return u == 1.0 ? x : log_u * x / (u - 1.0);
}

struct EdgeTerms {
  double psi;    // ψ of the edge
  double phi_p;  // its share of φ_p (start vertex)
  double phi_q;  // its share of φ_q (end vertex)
};

// docs/math.md §3.3: SRT = 2|BA| and BA·A10 = α/2 remove every singular piece. log_u = ln(1 + x)
// rounded (x = e.ratio_arg).
inline EdgeTerms edge_terms(const EdgeSetup& e, double alpha, double log_u, double log_qb,
                            double log_qc, double root_q, double inv_q) {
  const double x = e.ratio_arg;
  const double l10 = e.near_one != 0.0 ? log1p_from_log(x, 1.0 + x, log_u) : log_qc - log_qb;
  const double r_over_q = 2.0 * e.ab * inv_q;
  const double psi =
      -kInvFourPi * root_q * (2.0 * e.ba * alpha * inv_q + 0.5 * r_over_q * l10 + log_qc - 2.0);
  const double ba_l10 = 0.5 * e.ba * l10 * inv_q;
  const double half_alpha_r = 0.5 * alpha * r_over_q;
  return {psi, kInvTwoPi * (alpha + half_alpha_r - ba_l10),  // (α/2)(2 + R/Q) − BA·L10/(2Q)
          kInvTwoPi * (ba_l10 - half_alpha_r)};              // BA·L10/(2Q) − (α/2)(R/Q)
}

// |a|², √|a|² and 1/|a|² of edge a = q − p: per cage in the blocked form, per point edge by edge.
struct EdgeLength {
  double q, root_q, inv_q;
};

inline EdgeLength edge_length(double ax, double ay) {
  const double q = ax * ax + ay * ay;
  return {q, std::sqrt(q), 1.0 / q};
}

inline bool normal_square(double q) {
  return q > kTiny && q < kHuge;
}

double log_square_length(Vec2 s) {
  const double q = s.x * s.x + s.y * s.y;
  if (normal_square(q)) return deterministic_log(q);
  return 2.0 * std::log(std::hypot(s.x, s.y));
}

constexpr std::size_t kBlock = 128;

}  // namespace

// Each user edge j = v_j → v_{j+1} is evaluated in its CCW-normalised direction p → q (swapped
// endpoints when σ < 0), so the formulas see a positively oriented cage without reversing any
// list: φ goes to the same vertices, ψ belongs to the same segment (−∫G dσ does not depend on
// the direction). Vertex j gets `own` from edge j (as p when σ > 0, as q otherwise) and `other`
// from edge j − 1.
void green_raw_edge_by_edge(std::span<const Vec2> cage, double sigma, Vec2 eta,
                            std::span<double> phi, std::span<double> psi) {
  const std::size_t n = cage.size();
  const bool forward = sigma > 0.0;
  const double log_first = log_square_length(cage[0] - eta);
  double log_cur = log_first;
  double own_first = 0.0;
  double other_prev = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = j + 1 == n ? 0 : j + 1;
    const double log_next = k == 0 ? log_first : log_square_length(cage[k] - eta);
    const Vec2 p = cage[forward ? j : k];
    const Vec2 q = cage[forward ? k : j];
    const Vec2 b = p - eta;
    const Vec2 c = q - eta;
    const double log_qb = forward ? log_cur : log_next;
    const double log_qc = forward ? log_next : log_cur;
    const double ax = q.x - p.x, ay = q.y - p.y;
    const EdgeLength l = edge_length(ax, ay);
    const EdgeSetup e =
        edge_setup(ax, ay, b.x, b.y, c.x, c.y, b.x * b.x + b.y * b.y, log_qb, log_qc);
    const EdgeTerms t =
        edge_terms(e, deterministic_atan2(e.ba, e.dot_bc), deterministic_log(1.0 + e.ratio_arg),
                   log_qb, log_qc, l.root_q, l.inv_q);
    psi[j] = t.psi;
    const double own = forward ? t.phi_p : t.phi_q;
    if (j == 0) {
      own_first = own;
    } else {
      phi[j] = other_prev + own;
    }
    other_prev = forward ? t.phi_q : t.phi_p;
    log_cur = log_next;
  }
  phi[0] = other_prev + own_first;
}

void GreenCageConstants::assign(std::span<const Vec2> cage, double cage_sigma) {
  const std::size_t n = cage.size();
  vertices.clear();  // describes nothing until complete, should an allocation throw
  sigma = cage_sigma;
  ax.resize(n);
  ay.resize(n);
  root_q.resize(n);
  inv_q.resize(n);
  const bool forward = sigma > 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = j + 1 == n ? 0 : j + 1;
    const Vec2 p = cage[forward ? j : k];
    const Vec2 q = cage[forward ? k : j];
    ax[j] = q.x - p.x;
    ay[j] = q.y - p.y;
    const EdgeLength l = edge_length(ax[j], ay[j]);
    root_q[j] = l.root_q;
    inv_q[j] = l.inv_q;
  }
  vertices.assign(cage.begin(), cage.end());
}

bool GreenCageConstants::describes(std::span<const Vec2> cage) const {
  return cage.size() == vertices.size() &&
         std::memcmp(cage.data(), vertices.data(), cage.size() * sizeof(Vec2)) == 0;
}

// The edge-by-edge operations in three passes per block of kBlock edges (setup, transcendental
// functions, terms), each a loop over arrays that the compiler vectorises; the σ < 0 direction
// is the same loop on arrays shifted by one vertex.
MORPHOX_VECTOR_CLONES
bool green_raw_blocked(const GreenCageConstants& cage, Vec2 eta, std::span<double> phi,
                       std::span<double> psi, VectorIsa isa) {
  const std::size_t n = cage.vertices.size();
  const Vec2* v = cage.vertices.data();
  const bool forward = cage.sigma > 0.0;
  // Vertex arrays (base + k for k ≤ m): minus η, squared length, its ln.
  double sx[kBlock + 1], sy[kBlock + 1], sq[kBlock + 1], log_sq[kBlock + 1];
  // Edge arrays (edge base + k).
  double ba[kBlock], dot_bc[kBlock], arg[kBlock], near_one[kBlock], ab[kBlock];
  double alpha[kBlock], log_u[kBlock], own[kBlock];
  double other[kBlock + 1];  // other[k + 1]: edge base + k; other[0]: the edge before the block
  long special = 0;
  double own_first = 0.0;
  other[0] = 0.0;
  for (std::size_t base = 0; base < n; base += kBlock) {
    const std::size_t m = std::min(kBlock, n - base);
    vertex_block_minus(v, n, base, m, eta, sx, sy);
    for (std::size_t k = 0; k <= m; ++k) {
      sq[k] = sx[k] * sx[k] + sy[k] * sy[k];
      special |= long(!normal_square(sq[k]));  // NaN fails too
    }
    log_array(sq, log_sq, m + 1, isa);

    const std::size_t ip = forward ? 0 : 1;  // p of edge base + k is vertex base + k + ip
    const std::size_t iq = 1 - ip;
    const double* ax = cage.ax.data() + base;
    const double* ay = cage.ay.data() + base;
    for (std::size_t k = 0; k < m; ++k) {
      const EdgeSetup e = edge_setup(ax[k], ay[k], sx[k + ip], sy[k + ip], sx[k + iq], sy[k + iq],
                                     sq[k + ip], log_sq[k + ip], log_sq[k + iq]);
      ba[k] = e.ba;
      dot_bc[k] = e.dot_bc;
      arg[k] = e.ratio_arg;
      log_u[k] = 1.0 + e.ratio_arg;
      near_one[k] = e.near_one;
      ab[k] = e.ab;
    }
    atan2_array(ba, dot_bc, alpha, m, isa);
    log_array(log_u, log_u, m, isa);

    const double* root_q = cage.root_q.data() + base;
    const double* inv_q = cage.inv_q.data() + base;
    for (std::size_t k = 0; k < m; ++k) {
      const EdgeSetup e{ba[k], dot_bc[k], arg[k], near_one[k], ab[k]};
      const EdgeTerms t =
          edge_terms(e, alpha[k], log_u[k], log_sq[k + ip], log_sq[k + iq], root_q[k], inv_q[k]);
      psi[base + k] = t.psi;
      own[k] = forward ? t.phi_p : t.phi_q;
      other[k + 1] = forward ? t.phi_q : t.phi_p;
    }
    if (base == 0) own_first = own[0];
    for (std::size_t k = base == 0 ? 1 : 0; k < m; ++k) phi[base + k] = other[k] + own[k];
    other[0] = other[m];
  }
  if (special) return false;
  phi[0] = other[0] + own_first;
  return true;
}

}  // namespace morphox::coordinates_detail
