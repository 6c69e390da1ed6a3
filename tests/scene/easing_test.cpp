#include "scene/easing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace morphox {
namespace {

double bezier_x(double x1, double x2, double u) {
  return 3 * (1 - u) * (1 - u) * u * x1 + 3 * (1 - u) * u * u * x2 + u * u * u;
}

TEST(EasingKeywords, KnownValues) {
  EXPECT_EQ(easing_from_keyword("ease")->bezier, (std::array<double, 4>{0.25, 0.1, 0.25, 1.0}));
  EXPECT_EQ(easing_from_keyword("ease-in")->bezier, (std::array<double, 4>{0.42, 0, 1, 1}));
  EXPECT_EQ(easing_from_keyword("ease-out")->bezier, (std::array<double, 4>{0, 0, 0.58, 1}));
  EXPECT_EQ(easing_from_keyword("ease-in-out")->bezier, (std::array<double, 4>{0.42, 0, 0.58, 1}));
  EXPECT_TRUE(easing_from_keyword("linear")->is_linear());
  EXPECT_FALSE(easing_from_keyword("bounce"));
}

TEST(EasingApply, LinearIsIdentity) {
  Easing linear;
  for (double t = 0; t <= 1.0; t += 0.125) EXPECT_EQ(apply_easing(linear, t), t);
}

TEST(EasingApply, EaseInOutIsSymmetric) {
  Easing e = *easing_from_keyword("ease-in-out");
  EXPECT_NEAR(apply_easing(e, 0.5), 0.5, 1e-9);
  for (double t = 0.05; t < 1.0; t += 0.1) {
    EXPECT_NEAR(apply_easing(e, t) + apply_easing(e, 1 - t), 1.0, 1e-9) << t;
  }
  EXPECT_EQ(apply_easing(e, 0.0), 0.0);
  EXPECT_NEAR(apply_easing(e, 1.0), 1.0, 1e-12);
}

TEST(EasingApply, MonotoneAndEndsFixed) {
  for (const char* name : {"ease", "ease-in", "ease-out", "ease-in-out"}) {
    Easing e = *easing_from_keyword(name);
    double previous = -1;
    for (int i = 0; i <= 100; ++i) {
      double y = apply_easing(e, i / 100.0);
      EXPECT_GE(y, previous) << name;
      previous = y;
    }
    EXPECT_NEAR(apply_easing(e, 0.0), 0.0, 1e-9);
    EXPECT_NEAR(apply_easing(e, 1.0), 1.0, 1e-9);
  }
}

TEST(EasingSolve, ResidualBelowTolerance) {
  // Includes curves with flat spots in x (x1 = x2 = 0 or 1) where Newton alone stalls.
  const double curves[][2] = {{0.42, 0.58}, {0.25, 0.25}, {0, 1},    {1, 0},
                              {0, 0},       {1, 1},       {0.9, 0.1}};
  for (const auto& c : curves) {
    for (int i = 0; i <= 1000; ++i) {
      double t = i / 1000.0;
      double u = solve_bezier_x(c[0], c[1], t);
      EXPECT_LT(std::abs(bezier_x(c[0], c[1], u) - t), 1e-7) << c[0] << "," << c[1] << " t=" << t;
    }
  }
}

TEST(EasingApply, InputOutsideUnitIntervalIsClamped) {
  Easing e = *easing_from_keyword("ease");
  EXPECT_EQ(apply_easing(e, -0.5), apply_easing(e, 0.0));
  EXPECT_EQ(apply_easing(e, 1.5), apply_easing(e, 1.0));
}

TEST(EasingApply, OvershootAllowed) {
  Easing back{{0.3, -0.5, 0.7, 1.5}};
  double lowest = 1;
  double highest = 0;
  for (int i = 0; i <= 100; ++i) {
    double y = apply_easing(back, i / 100.0);
    lowest = std::min(lowest, y);
    highest = std::max(highest, y);
  }
  EXPECT_LT(lowest, 0.0);
  EXPECT_GT(highest, 1.0);
}

}  // namespace
}  // namespace morphox
