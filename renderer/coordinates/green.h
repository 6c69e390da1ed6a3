#pragma once
/// Green coordinates (Lipman, Levin, Cohen-Or 2008) in the sign-consistent, singularity-free
/// form of MATH.md §3.3, their exterior extension through open edges (§3.5), and the exact
/// complex derivative of the deformed map via Cauchy–Green coordinates (§3.6).

#include <complex>
#include <span>

#include "scene/vec2.h"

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
Vec2 green_deform(std::span<const Vec2> rest, std::span<const Vec2> pose, std::span<const double> phi,
                  std::span<const double> psi);

/// The complex derivative f'(z) of the deformed map at `eta` (MATH.md §3.6); the Jacobian
/// of F is [[Re f', −Im f'], [Im f', Re f']].
std::complex<double> green_derivative(std::span<const Vec2> rest, std::span<const Vec2> pose,
                                      Vec2 eta);

}  // namespace morphox
