#pragma once
/// Cubic Hermite splines through keyed channel vectors (docs/math.md §5.1): non-uniform
/// Catmull–Rom and Kochanek–Bartels (TCB) tangents, natural end conditions.
///
/// A spline runs through N keys; key i sits at time `times[i]` (strictly increasing) with
/// `values[i]`, a vector of C channels (e.g. x0, y0, x1, y1, … of a cage). Segment k joins key
/// k to key k+1 and is evaluated at a local parameter s ∈ [0, 1] (s may leave [0, 1] when an
/// easing overshoots; the cubic is then extrapolated).

#include <span>
#include <vector>

#include "morphox/scene.h"

namespace morphox {

/// The four cubic Hermite basis functions at s: p(s) = h00·p0 + h10·Δ·m0 + h01·p1 + h11·Δ·m1.
struct HermiteBasis {
  double h00 = 1.0, h10 = 0.0, h01 = 0.0, h11 = 0.0;
};
HermiteBasis hermite_basis(double s);

/// Kochanek–Bartels tangents (time derivatives) of one channel at an interior key at time t0,
/// between keys at t_prev < t0 < t_next with values x_prev, x0, x_next. `incoming` ends the
/// segment arriving at the key, `outgoing` starts the one leaving it; they differ only when
/// continuity ≠ 0. All-zero parameters give the non-uniform Catmull–Rom tangent (both equal).
struct KeyTangents {
  double incoming = 0.0;
  double outgoing = 0.0;
};
KeyTangents kochanek_bartels_tangents(double t_prev, double t0, double t_next, double x_prev,
                                      double x0, double x_next, const TcbParameters& parameters);

/// Writes the C channels of segment k at local parameter s into `out` (size C).
/// `parameters[i]` shapes key i's tangents; an empty span means all zero (Catmull–Rom).
/// Interior keys use kochanek_bartels_tangents; the first and last key use the natural end
/// condition (zero second derivative), so a spline through two keys is a straight line.
/// Requires times.size() == values.size() ≥ 2, k + 1 < N, every values[i].size() ≥ C.
void evaluate_spline_segment(std::span<const double> times,
                             std::span<const std::vector<double>> values,
                             std::span<const TcbParameters> parameters, std::size_t k, double s,
                             std::span<double> out);

}  // namespace morphox
