#include "scene/easing.h"

#include <algorithm>
#include <cmath>

#include "scene/enum_names.h"

namespace morphox {
namespace {

// One coordinate of the Bézier in Horner form (Blink/WebKit UnitBezier): with end points 0 and
// 1, c = 3 p1, b = 3 (p2 − p1) − c, a = 1 − c − b, and f(u) = ((a u + b) u + c) u.
struct BezierAxis {
  double c, b, a;
  BezierAxis(double p1, double p2) : c(3.0 * p1), b(3.0 * (p2 - p1) - c), a(1.0 - c - b) {}
  double value(double u) const { return ((a * u + b) * u + c) * u; }
  double slope(double u) const { return (3.0 * a * u + 2.0 * b) * u + c; }
};

constexpr double solve_epsilon = 1e-9;

}  // namespace

std::optional<Easing> easing_from_keyword(std::string_view keyword) {
  for (const EasingKeyword& k : easing_keywords) {
    if (k.name == keyword) return k.easing;
  }
  return std::nullopt;
}

double solve_bezier_x(double x1, double x2, double t) {
  t = std::clamp(t, 0.0, 1.0);
  const BezierAxis x(x1, x2);
  // Newton from u = t converges in a few steps on most curves; it can stall where the slope
  // vanishes, so fall back to bisection, which always works because x is monotone on [0, 1].
  double u = t;
  for (int i = 0; i < 8; ++i) {
    double residual = x.value(u) - t;
    if (std::abs(residual) < solve_epsilon) return u;
    double slope = x.slope(u);
    if (std::abs(slope) < 1e-6) break;
    u -= residual / slope;
    if (u < 0.0 || u > 1.0) break;
  }
  double lo = 0.0;
  double hi = 1.0;
  u = t;
  for (int i = 0; i < 100; ++i) {
    double value = x.value(u);
    if (std::abs(value - t) < solve_epsilon) break;
    if (value < t) {
      lo = u;
    } else {
      hi = u;
    }
    u = 0.5 * (lo + hi);
  }
  return u;
}

double apply_easing(const Easing& easing, double t) {
  if (easing.is_linear()) return t;
  t = std::clamp(t, 0.0, 1.0);
  const auto& p = easing.bezier;
  double u = solve_bezier_x(p[0], p[2], t);
  return BezierAxis(p[1], p[3]).value(u);
}

}  // namespace morphox
