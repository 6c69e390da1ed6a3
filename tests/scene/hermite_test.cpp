#include "scene/hermite.h"

#include <gtest/gtest.h>

#include <cmath>

namespace morphox {
namespace {

TEST(HermiteBasis, EndValuesAndPartitionOfUnity) {
  const HermiteBasis b0 = hermite_basis(0.0), b1 = hermite_basis(1.0);
  EXPECT_EQ(b0.h00, 1.0);
  EXPECT_EQ(b0.h01, 0.0);
  EXPECT_EQ(b1.h00, 0.0);
  EXPECT_EQ(b1.h01, 1.0);
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    const HermiteBasis b = hermite_basis(s);
    EXPECT_NEAR(b.h00 + b.h01, 1.0, 1e-15);
  }
}

TEST(KochanekBartels, ZeroParametersGiveTheParabolaDerivative) {
  // x(t) = t² through unevenly spaced keys: the non-uniform Catmull–Rom tangent is x'(t0) = 2·t0.
  const double tp = -1.0, t0 = 2.0, tn = 7.0;
  const KeyTangents m = kochanek_bartels_tangents(tp, t0, tn, tp * tp, t0 * t0, tn * tn, {});
  EXPECT_NEAR(m.incoming, 4.0, 1e-12);
  EXPECT_NEAR(m.outgoing, 4.0, 1e-12);
}

TEST(KochanekBartels, UniformFormula) {
  // Uniform spacing h: outgoing = ((1−T)(1+C)(1+B)(x0−x−1) + (1−T)(1−C)(1−B)(x1−x0)) / 2h.
  const TcbParameters p{0.3, -0.4, 0.2};
  const double h = 2.0, xp = 1.0, x0 = 4.0, xn = 3.0;
  const KeyTangents m = kochanek_bartels_tangents(0.0, h, 2 * h, xp, x0, xn, p);
  const double T = p.tension, C = p.continuity, B = p.bias;
  EXPECT_NEAR(
      m.outgoing,
      ((1 - T) * (1 + C) * (1 + B) * (x0 - xp) + (1 - T) * (1 - C) * (1 - B) * (xn - x0)) / (2 * h),
      1e-12);
  EXPECT_NEAR(
      m.incoming,
      ((1 - T) * (1 - C) * (1 + B) * (x0 - xp) + (1 - T) * (1 + C) * (1 - B) * (xn - x0)) / (2 * h),
      1e-12);
  // Full tension: zero tangents.
  const KeyTangents flat = kochanek_bartels_tangents(0.0, h, 2 * h, xp, x0, xn, {1.0, 0.0, 0.0});
  EXPECT_EQ(flat.incoming, 0.0);
  EXPECT_EQ(flat.outgoing, 0.0);
}

TEST(SplineSegment, TwoKeysAreAStraightLine) {
  const std::vector<double> times{3.0, 8.0};
  const std::vector<std::vector<double>> values{{1.0, -2.0}, {6.0, 8.0}};
  for (double s : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    double out[2];
    evaluate_spline_segment(times, values, {}, 0, s, out);
    EXPECT_NEAR(out[0], 1.0 + 5.0 * s, 1e-12);
    EXPECT_NEAR(out[1], -2.0 + 10.0 * s, 1e-12);
  }
}

TEST(SplineSegment, ReproducesAQuadraticInTheInterior) {
  // Keys on x = t² (uneven): tangents are exact at interior keys, so the middle segment of a
  // four-key spline matches t² where both its tangents are interior.
  const std::vector<double> times{0.0, 1.0, 4.0, 5.0};
  std::vector<std::vector<double>> values;
  for (double t : times) values.push_back({t * t});
  for (double s : {0.2, 0.5, 0.7}) {
    double out[1];
    evaluate_spline_segment(times, values, {}, 1, s, out);
    const double t = 1.0 + 3.0 * s;
    EXPECT_NEAR(out[0], t * t, 1e-12);
  }
}

TEST(SplineSegment, NaturalEndHasZeroSecondDerivative) {
  const std::vector<double> times{0.0, 2.0, 3.0};
  const std::vector<std::vector<double>> values{{0.0}, {5.0}, {1.0}};
  auto x = [&](double t) {
    double out[1];
    const std::size_t k = t < 2.0 ? 0 : 1;
    evaluate_spline_segment(times, values, {}, k, (t - times[k]) / (times[k + 1] - times[k]), out);
    return out[0];
  };
  const double h = 1e-4;
  EXPECT_NEAR((x(2 * h) - 2 * x(h) + x(0.0)) / (h * h), 0.0, 1e-2);
  EXPECT_NEAR((x(3.0) - 2 * x(3.0 - h) + x(3.0 - 2 * h)) / (h * h), 0.0, 1e-2);
}

}  // namespace
}  // namespace morphox
