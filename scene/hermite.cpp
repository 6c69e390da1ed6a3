#include "scene/hermite.h"

namespace morphox {

HermiteBasis hermite_basis(double s) {
  const double s2 = s * s, s3 = s2 * s;
  return {2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s, -2.0 * s3 + 3.0 * s2, s3 - s2};
}

KeyTangents kochanek_bartels_tangents(double t_prev, double t0, double t_next, double x_prev,
                                      double x0, double x_next, const TcbParameters& p) {
  const double t = p.tension, c = p.continuity, b = p.bias;
  const double ka = (1 - t) * (1 + c) * (1 + b), kb = (1 - t) * (1 - c) * (1 - b);
  const double kc = (1 - t) * (1 - c) * (1 + b), kd = (1 - t) * (1 + c) * (1 - b);
  const double before = t0 - t_prev, after = t_next - t0;
  // Each difference weighted by the square of the *other* interval: the derivative of the
  // parabola through the three keys when all parameters are zero (uneven spacing handled).
  const double in_term = after * after * (x0 - x_prev);
  const double out_term = before * before * (x_next - x0);
  const double denominator = after * before * (t_next - t_prev);
  return {(kc * in_term + kd * out_term) / denominator,
          (ka * in_term + kb * out_term) / denominator};
}

void evaluate_spline_segment(std::span<const double> times,
                             std::span<const std::vector<double>> values,
                             std::span<const TcbParameters> parameters, std::size_t k, double s,
                             std::span<double> out) {
  const std::size_t n = times.size();
  const double t0 = times[k], t1 = times[k + 1], delta = t1 - t0;
  const bool natural_start = k == 0;
  const bool natural_end = k + 2 >= n;
  const TcbParameters zero{};
  const TcbParameters& p0 = parameters.empty() ? zero : parameters[k];
  const TcbParameters& p1 = parameters.empty() ? zero : parameters[k + 1];
  const HermiteBasis h = hermite_basis(s);
  const std::vector<double>& x0 = values[k];
  const std::vector<double>& x1 = values[k + 1];
  for (std::size_t c = 0; c < out.size(); ++c) {
    const double slope = (x1[c] - x0[c]) / delta;
    double m0 = slope, m1 = slope;
    if (!natural_start) {
      m0 = kochanek_bartels_tangents(times[k - 1], t0, t1, values[k - 1][c], x0[c], x1[c], p0)
               .outgoing;
    }
    if (!natural_end) {
      m1 = kochanek_bartels_tangents(t0, t1, times[k + 2], x0[c], x1[c], values[k + 2][c], p1)
               .incoming;
    }
    // Natural ends: zero second derivative at the free end, p''(end) = 0 ⇔ m_end = (3·slope −
    // m_other)/2. With both ends free the segment is the straight line (m0 = m1 = slope).
    if (natural_start && !natural_end) m0 = 0.5 * (3.0 * slope - m1);
    if (natural_end && !natural_start) m1 = 0.5 * (3.0 * slope - m0);
    out[c] = h.h00 * x0[c] + h.h10 * delta * m0 + h.h01 * x1[c] + h.h11 * delta * m1;
  }
}

}  // namespace morphox
