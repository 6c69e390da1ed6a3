// The array ln and atan2 of the coordinate functions: the same bits on every instruction set as
// the scalar functions, and within SLEEF's stated 3.5 ulp of the standard library.

#include "renderer/coordinates/vector_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace morphox {
namespace {

using coordinates_detail::VectorIsa;

std::vector<VectorIsa> isas() {
  std::vector<VectorIsa> all = {VectorIsa::scalar, VectorIsa::sse2};
  if (coordinates_detail::fastest_vector_isa() == VectorIsa::avx) all.push_back(VectorIsa::avx);
  return all;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Distance in units in the last place between two finite doubles of the same sign.
double ulps(double got, double want) {
  if (got == want) return 0.0;
  return std::abs(got - want) / (std::nextafter(std::abs(want), INFINITY) - std::abs(want));
}

// Log-uniform magnitudes over the whole range, both signs, plus the special values.
std::vector<double> arguments(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> exponent(-1070.0, 1020.0);
  std::uniform_real_distribution<double> near_one(-0.5, 0.5);
  std::vector<double> x;
  for (std::size_t i = 0; i < count; ++i) {
    const double magnitude = i % 3 == 0 ? 1.0 + near_one(rng) : std::exp2(exponent(rng));
    x.push_back(i % 5 == 4 ? -magnitude : magnitude);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const double special :
       {0.0, -0.0, 1.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
        std::numeric_limits<double>::max(), 1.0 + 0x1p-52, 1.0 - 0x1p-53}) {
    x.push_back(special);
  }
  return x;
}

TEST(VectorMath, ArraysGiveTheScalarBitsOnEveryInstructionSet) {
  const std::vector<double> x = arguments(1003, 1);  // not a multiple of 4: the tails too
  const std::vector<double> y = arguments(1003, 2);
  for (const VectorIsa isa : isas()) {
    std::vector<double> log_out(x.size()), atan2_out(x.size());
    coordinates_detail::log_array(x.data(), log_out.data(), x.size(), isa);
    coordinates_detail::atan2_array(y.data(), x.data(), atan2_out.data(), x.size(), isa);
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_EQ(bits(log_out[i]), bits(coordinates_detail::deterministic_log(x[i])))
          << "isa " << int(isa) << " ln " << x[i];
      ASSERT_EQ(bits(atan2_out[i]), bits(coordinates_detail::deterministic_atan2(y[i], x[i])))
          << "isa " << int(isa) << " atan2 " << y[i] << ", " << x[i];
    }
  }
}

TEST(VectorMath, WithinThreeAndAHalfUlpOfTheStandardLibrary) {
  const std::vector<double> x = arguments(20000, 3);
  const std::vector<double> y = arguments(20000, 4);
  double worst_log = 0.0, worst_atan2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double want_log = std::log(x[i]), got_log = coordinates_detail::deterministic_log(x[i]);
    if (std::isnan(want_log)) {
      EXPECT_TRUE(std::isnan(got_log)) << x[i];
    } else if (std::isinf(want_log)) {
      EXPECT_EQ(got_log, want_log) << x[i];
    } else {
      worst_log = std::max(worst_log, ulps(got_log, want_log));
    }
    const double want_atan2 = std::atan2(y[i], x[i]);
    const double got_atan2 = coordinates_detail::deterministic_atan2(y[i], x[i]);
    if (std::isnan(want_atan2)) {
      EXPECT_TRUE(std::isnan(got_atan2)) << y[i] << ", " << x[i];
    } else if (want_atan2 == 0.0) {
      EXPECT_EQ(bits(got_atan2), bits(want_atan2)) << y[i] << ", " << x[i];  // signed zero
    } else if (std::abs(want_atan2) >= std::numeric_limits<double>::min()) {
      ASSERT_EQ(std::signbit(got_atan2), std::signbit(want_atan2)) << y[i] << ", " << x[i];
      worst_atan2 = std::max(worst_atan2, ulps(got_atan2, want_atan2));
    }
  }
  // std:: is correctly rounded to within 0.5 ulp or so; SLEEF's u35 bound is 3.5 ulp.
  EXPECT_LE(worst_log, 4.0);
  EXPECT_LE(worst_atan2, 4.0);
  RecordProperty("worst_log_ulps", std::to_string(worst_log));
  RecordProperty("worst_atan2_ulps", std::to_string(worst_atan2));
}

}  // namespace
}  // namespace morphox
