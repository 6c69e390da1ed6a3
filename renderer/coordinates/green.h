#pragma once
/// Green coordinates (Lipman, Levin, Cohen-Or 2008) in the sign-consistent, singularity-free
/// form of docs/math.md §3.3, their exterior extension through open edges (§3.5), and the exact
/// complex derivative of the deformed map via Cauchy–Green coordinates (§3.6).
///
/// Shared conventions: vertices in pixel space (any orientation; it is normalised internally
/// and every result is in the user's vertex order), edge j = v_j → v_{j+1}, n_j its unit
/// outward normal, L the diameter of the cage's bounding box, complex numbers z = x + i·y in
/// the same (y-down) coordinates. A point exactly at a vertex is evaluated at that vertex
/// moved inward by 1e-9·L (along the bisector of the interior angle); a point exactly on an
/// edge gets the limit from inside. All functions throw std::invalid_argument on a size
/// mismatch, n < 3, a zero-length edge or zero signed area. No heap allocation, except that
/// green_coordinates keeps, per thread, the per-edge constants of the last cage it evaluated
/// (compared bit for bit on every call; reallocated only when a larger cage comes).

#include <complex>
#include <cstddef>
#include <span>

#include "morphox/vec2.h"

namespace morphox {

/// Raw Green coordinates of point `eta` for the closed polygon `cage` (either orientation;
/// orientation is normalised internally, results are in the user's vertex order).
/// - phi: n values, one per vertex. psi: n values, ψ_j for edge j = v_j → v_{j+1}.
/// Inside: Σφ = 1 and Σφ_i v_i + Σψ_j n_j = eta, with n_j the unit outward normal of edge j.
/// Outside: Σφ = 0 and the sum is 0. Finite everywhere except exactly at a vertex, where the
/// point is moved inward by 1e-9·L first. Throws std::invalid_argument on size mismatch.
void green_coordinates(std::span<const Vec2> cage, Vec2 eta, std::span<double> phi,
                       std::span<double> psi);

/// Unit outward normal of every edge of `cage` (user order, edge j = v_j → v_{j+1}).
void green_edge_normals(std::span<const Vec2> cage, std::span<Vec2> normals);

/// F(eta) = Σ φ_i v'_i + Σ ψ_j s_j n'_j with s_j = |e'_j| / |e_j|, for coordinates already
/// computed against `rest` and a deformed cage `pose` (same vertex order).
/// s_j n'_j is the edge vector e'_j turned like e_j → ℓ_j n_j in the rest cage, divided by ℓ_j
/// (linear in the pose, so F reproduces similarities even if the pose flips orientation).
Vec2 green_deform(std::span<const Vec2> rest, std::span<const Vec2> pose,
                  std::span<const double> phi, std::span<const double> psi);

/// The complex derivative f'(z) of the deformed map at `eta` (docs/math.md §3.6); the Jacobian
/// of F is [[Re f', −Im f'], [Im f', Re f']].
std::complex<double> green_derivative(std::span<const Vec2> rest, std::span<const Vec2> pose,
                                      Vec2 eta);

/// Cauchy–Green coordinates C_i(z) (Weber, Ben-Chen, Gotsman 2009; docs/math.md §3.6) of `eta`.
/// - out: n complex values in user order with Σ C_i w_i = green_deform(...) for any pose
///   w_i = x'_i + i·y'_i; equivalently C_i = φ_i − i·σ·(ψ_{i−1}/ℓ_{i−1} − ψ_i/ℓ_i) with σ = +1
///   for signed area > 0 and −1 otherwise. Σ C_i = 1 inside, 0 outside.
void cauchy_green_coordinates(std::span<const Vec2> cage, Vec2 eta,
                              std::span<std::complex<double>> out);

/// Exterior extension through the open edge `open_edge` (docs/math.md §3.5, partial cages): adds
/// the exact representation eta = α₁ v_j + α₂ v_{j+1} + β n_j to raw coordinates computed at
/// `eta` (φ_j += α₁, φ_{j+1} += α₂, ψ_j += β), so the deformed map continues analytically
/// through edge j. Only meaningful in the exit region of that edge (see below); across any
/// other edge the extended map does not match the interior one.
/// - phi, psi: n values each, raw green_coordinates at `eta`, updated in place.
void green_extend_through_open_edge(std::span<const Vec2> cage, std::size_t open_edge, Vec2 eta,
                                    std::span<double> phi, std::span<double> psi);

/// True when `eta` lies in the exit region of edge `open_edge`: its projection parameter
/// α₂ = (eta − v_j)·e_j / |e_j|² is in [0, 1] and its signed distance β along the outward
/// normal n_j is > 0.
bool green_in_open_edge_exit_region(std::span<const Vec2> cage, std::size_t open_edge, Vec2 eta);

}  // namespace morphox
