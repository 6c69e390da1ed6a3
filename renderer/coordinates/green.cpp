#include "renderer/coordinates/green.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/geometry.h"
#include "core/vector_clones.h"
#include "renderer/coordinates/green_raw.h"
#include "renderer/coordinates/robust_length.h"
#include "renderer/coordinates/vertex_block.h"

namespace morphox {
namespace {

using coordinates_detail::fastest_vector_isa;
using coordinates_detail::green_raw_blocked;
using coordinates_detail::green_raw_edge_by_edge;
using coordinates_detail::GreenCageConstants;
using coordinates_detail::robust_length;

constexpr double kInvTwoPi = 0.5 * std::numbers::inv_pi;

// A query exactly at a vertex (where ln|v − η| = −∞) is moved inward by this fraction of L.
// GC are continuous up to the boundary from inside, so the shift changes values by O(1e-9).
constexpr double kVertexNudge = 1e-9;

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("green coordinates: " + what);
}

std::size_t next_index(std::size_t i, std::size_t n) {
  return i + 1 == n ? 0 : i + 1;
}

// Validates the cage and returns σ = +1 for signed area > 0 ("CCW" in the computing frame),
// −1 otherwise, naming the first problem. Vertices relative to v_0 keep the sum free of the
// cancellation that large pixel offsets would cause.
double diagnosed_orientation(std::span<const Vec2> cage) {
  const std::size_t n = cage.size();
  if (n < 3) fail("cage needs n >= 3");
  double twice_area = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    // Checked before any arithmetic so that inf − inf cannot raise FE_INVALID under FP traps.
    if (!std::isfinite(cage[j].x) || !std::isfinite(cage[j].y)) fail("cage vertex is not finite");
    const std::size_t k = next_index(j, n);
    if (cage[j] == cage[k]) fail("zero-length edge " + std::to_string(j));
    twice_area += cross(cage[j] - cage[0], cage[k] - cage[0]);
  }
  if (!std::isfinite(twice_area)) fail("cage coordinates overflow");
  if (twice_area == 0.0) fail("cage has zero signed area");
  return twice_area > 0.0 ? 1.0 : -1.0;
}

// The checks of diagnosed_orientation without a branch per vertex, so that the compiler
// vectorises them (they run for every query point): true when no edge has zero length; a vertex
// that is not finite makes the area NaN or infinite. The area is summed in four interleaved
// partial sums over blocks, a fixed order that vectorises and is the same in every
// instruction-set copy.
constexpr std::size_t kAreaBlock = 64;

MORPHOX_VECTOR_CLONES
bool plain_cage_twice_area(std::span<const Vec2> cage, double& twice_area) {
  const std::size_t n = cage.size();
  const Vec2* v = cage.data();
  long bad = 0;
  const Vec2 o = v[0];
  double x[kAreaBlock + 1], y[kAreaBlock + 1], terms[kAreaBlock];
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t base = 0; base < n; base += kAreaBlock) {
    const std::size_t m = std::min(kAreaBlock, n - base);
    coordinates_detail::vertex_block_minus(v, n, base, m, o, x, y);
    for (std::size_t k = 0; k < m; ++k) {
      bad |= long(x[k] == x[k + 1]) & long(y[k] == y[k + 1]);
      terms[k] = x[k] * y[k + 1] - y[k] * x[k + 1];
    }
    for (std::size_t k = m; k % 4 != 0; ++k) terms[k] = 0.0;
    for (std::size_t k = 0; k < m; k += 4) {
      for (std::size_t l = 0; l < 4; ++l) sum[l] += terms[k + l];
    }
  }
  twice_area = (sum[0] + sum[1]) + (sum[2] + sum[3]);
  return !bad;
}

// σ as diagnosed_orientation, which names the problem when the fast checks find one.
double orientation_of(std::span<const Vec2> cage) {
  double twice_area = 0.0;
  // (Under FP traps the fast pass could trap on a vertex that is not finite; none are enabled.)
  if (cage.size() >= 3 && plain_cage_twice_area(cage, twice_area) && std::isfinite(twice_area) &&
      twice_area != 0.0) {
    return twice_area > 0.0 ? 1.0 : -1.0;
  }
  return diagnosed_orientation(cage);
}

void check_point(Vec2 eta) {
  if (!std::isfinite(eta.x) || !std::isfinite(eta.y)) fail("query point is not finite");
}

double bbox_diameter(std::span<const Vec2> cage) {
  const Box2 box = bounding_box(cage);
  return length(box.hi - box.lo);
}

// Unit inward normal of edge vector e in a cage of orientation σ (outward is σ(e.y, −e.x)/|e|).
Vec2 inward_normal(Vec2 e, double sigma) {
  return (sigma / length(e)) * Vec2{-e.y, e.x};
}

// eta itself, or, if it coincides with a vertex, that vertex moved inward by 1e-9·L. The sum of
// the two inward edge normals bisects the interior angle at convex and reflex vertices alike.
Vec2 off_vertex(std::span<const Vec2> cage, double sigma, Vec2 eta) {
  const std::size_t n = cage.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (cage[k] != eta) continue;
    const Vec2 e_in = cage[k] - cage[(k + n - 1) % n];
    const Vec2 e_out = cage[next_index(k, n)] - cage[k];
    Vec2 inward = inward_normal(e_in, sigma) + inward_normal(e_out, sigma);
    if (inward == Vec2{}) inward = inward_normal(e_out, sigma);  // degenerate spike
    return cage[k] + (kVertexNudge * bbox_diameter(cage) / length(inward)) * inward;
  }
  return eta;
}

// L10 = ln(|c|²/|b|²) for an edge a = c − b seen from η (b, c: endpoints minus η). Near 1 (η far
// from the edge) as log1p((|c|² − |b|²)/|b|²) with |c|² − |b|² = a·(b + c): no cancellation of
// two nearly equal logs. Otherwise the difference of the per-vertex logs ln|b|, ln|c|, which
// (unlike |b|²) cannot underflow next to a vertex.
double log_ratio(Vec2 a, Vec2 b, Vec2 c, double log_b, double log_c) {
  const double s = dot(b, b);
  const double diff = dot(a, b + c);
  if (std::abs(diff) < 0.5 * s) return std::log1p(diff / s);
  return 2.0 * (log_c - log_b);
}

// BA = cross(b, a) = cross(c, a) = |a| × signed distance of η from the edge line, taken with the
// shorter of b, c: next to an endpoint that vector is exact and tiny, and the other one would
// cancel (error u·|a|² instead of u·|BA|, 1e-7 relative at 1e-9·L from a vertex). Far from the
// edge both are relative-accurate, unlike cross(b, c) with c ≈ b.
double edge_cross(Vec2 a, Vec2 b, Vec2 c, double log_b, double log_c) {
  return log_c < log_b ? cross(c, a) : cross(b, a);
}

// Λ_k = log(B_{k+1}/B_k) = ½L10 + i·α_k for every user edge k (B = vertex − η), fed to `visit`.
// The principal branch is right because an edge subtends an angle in (−π, π) off the segment;
// on it, the zero is signed so that α = ±π is the interior limit for either orientation.
template <typename Visit>
void for_each_edge_log(std::span<const Vec2> cage, double sigma, Vec2 eta, Visit&& visit) {
  const std::size_t n = cage.size();
  const double log_first = std::log(robust_length(cage[0] - eta));
  double log_cur = log_first;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = next_index(k, n);
    const double log_next = m == 0 ? log_first : std::log(robust_length(cage[m] - eta));
    const Vec2 a = cage[m] - cage[k];
    const Vec2 b = cage[k] - eta;
    const Vec2 c = cage[m] - eta;
    const double ba = edge_cross(a, b, c, log_cur, log_next);
    const double alpha = std::atan2(ba == 0.0 ? std::copysign(0.0, sigma) : ba, dot(b, c));
    const std::complex<double> log_ratio_bc{0.5 * log_ratio(a, b, c, log_cur, log_next), alpha};
    visit(k, m, std::complex<double>{b.x, b.y}, std::complex<double>{c.x, c.y},
          std::complex<double>{a.x, a.y}, log_ratio_bc);
    log_cur = log_next;
  }
}

// The constants of the last cage this thread evaluated. Renders call green_coordinates for every
// mesh vertex with one cage: comparing its bits costs less than validating it and recomputing
// its edge lengths for each point, and gives the same results.
const GreenCageConstants& constants_of(std::span<const Vec2> cage) {
  thread_local GreenCageConstants last;
  if (!last.describes(cage)) {
    const double sigma = orientation_of(cage);  // throws before the cache changes
    last.assign(cage, sigma);
  }
  return last;
}

void check_size(std::size_t got, std::size_t n, const char* name) {
  if (got != n) fail(std::string(name) + ".size() != cage.size()");
}

}  // namespace

void green_coordinates(std::span<const Vec2> cage, Vec2 eta, std::span<double> phi,
                       std::span<double> psi) {
  const GreenCageConstants& constants = constants_of(cage);
  const double sigma = constants.sigma;
  check_size(phi.size(), cage.size(), "phi");
  check_size(psi.size(), cage.size(), "psi");
  check_point(eta);
  // The blocked form declines a point at a vertex (its distance squared is 0), so off_vertex's
  // O(n) search runs only then, or when a length leaves the normal range.
  if (green_raw_blocked(constants, eta, phi, psi, fastest_vector_isa())) return;
  green_raw_edge_by_edge(cage, sigma, off_vertex(cage, sigma, eta), phi, psi);
}

void green_edge_normals(std::span<const Vec2> cage, std::span<Vec2> normals) {
  const double sigma = orientation_of(cage);
  check_size(normals.size(), cage.size(), "normals");
  for (std::size_t j = 0; j < cage.size(); ++j) {
    normals[j] = -inward_normal(cage[next_index(j, cage.size())] - cage[j], sigma);
  }
}

Vec2 green_deform(std::span<const Vec2> rest, std::span<const Vec2> pose,
                  std::span<const double> phi, std::span<const double> psi) {
  const double sigma = orientation_of(rest);
  const std::size_t n = rest.size();
  check_size(pose.size(), n, "pose");
  check_size(phi.size(), n, "phi");
  check_size(psi.size(), n, "psi");
  Vec2 f;
  for (std::size_t i = 0; i < n; ++i) f += phi[i] * pose[i];
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = next_index(j, n);
    // s_j n'_j = σ(e'.y, −e'.x)/ℓ_j: the rest cage's edge-to-normal turn applied to e'_j.
    const Vec2 e = pose[k] - pose[j];
    f += (sigma * psi[j] / length(rest[k] - rest[j])) * Vec2{e.y, -e.x};
  }
  return f;
}

std::complex<double> green_derivative(std::span<const Vec2> rest, std::span<const Vec2> pose,
                                      Vec2 eta) {
  const double sigma = orientation_of(rest);
  check_size(pose.size(), rest.size(), "pose");
  check_point(eta);
  std::complex<double> sum;
  for_each_edge_log(rest, sigma, off_vertex(rest, sigma, eta),
                    [&](std::size_t k, std::size_t m, std::complex<double>, std::complex<double>,
                        std::complex<double> edge, std::complex<double> log_ratio_bc) {
                      const std::complex<double> dw{pose[m].x - pose[k].x, pose[m].y - pose[k].y};
                      sum += dw / edge * log_ratio_bc;
                    });
  // The Cauchy integral runs along the positive orientation: σ/(2πi) = −iσ/(2π).
  return std::complex<double>{0.0, -sigma * kInvTwoPi} * sum;
}

void cauchy_green_coordinates(std::span<const Vec2> cage, Vec2 eta,
                              std::span<std::complex<double>> out) {
  const double sigma = orientation_of(cage);
  check_size(out.size(), cage.size(), "out");
  check_point(eta);
  std::fill(out.begin(), out.end(), std::complex<double>{});
  // Edge k contributes B_{k+1}Λ_k/A_k to C_k and −B_kΛ_k/A_k to C_{k+1} (A_k = z_{k+1} − z_k).
  for_each_edge_log(
      cage, sigma, off_vertex(cage, sigma, eta),
      [&](std::size_t k, std::size_t m, std::complex<double> b, std::complex<double> c,
          std::complex<double> edge, std::complex<double> log_ratio_bc) {
        const std::complex<double> e = log_ratio_bc / edge;
        out[k] += c * e;
        out[m] -= b * e;
      });
  const std::complex<double> scale{0.0, -sigma * kInvTwoPi};
  for (std::complex<double>& value : out) value *= scale;
}

namespace {

struct EdgeFrame {
  double alpha2 = 0.0;  // projection parameter along v_j → v_{j+1}
  double beta = 0.0;    // signed distance along the outward normal
};

EdgeFrame edge_frame(std::span<const Vec2> cage, std::size_t open_edge, Vec2 eta) {
  const double sigma = orientation_of(cage);
  check_point(eta);
  if (open_edge >= cage.size()) fail("open edge index out of range");
  const Vec2 v = cage[open_edge];
  const Vec2 a = cage[next_index(open_edge, cage.size())] - v;
  const Vec2 d = eta - v;
  return {dot(d, a) / dot(a, a), sigma * cross(d, a) / length(a)};
}

}  // namespace

void green_extend_through_open_edge(std::span<const Vec2> cage, std::size_t open_edge, Vec2 eta,
                                    std::span<double> phi, std::span<double> psi) {
  const EdgeFrame frame = edge_frame(cage, open_edge, eta);
  check_size(phi.size(), cage.size(), "phi");
  check_size(psi.size(), cage.size(), "psi");
  phi[open_edge] += 1.0 - frame.alpha2;
  phi[next_index(open_edge, cage.size())] += frame.alpha2;
  psi[open_edge] += frame.beta;
}

bool green_in_open_edge_exit_region(std::span<const Vec2> cage, std::size_t open_edge, Vec2 eta) {
  const EdgeFrame frame = edge_frame(cage, open_edge, eta);
  return frame.alpha2 >= 0.0 && frame.alpha2 <= 1.0 && frame.beta > 0.0;
}

}  // namespace morphox
