#include "core/ordered_sum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace morphox {
namespace {

// The documented order, written out: lane k sums w[k], w[k + 4], …; then (0 + 1) + (2 + 3).
double lanes_then_pairs(const std::vector<double>& w) {
  double lane[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < w.size(); ++i) lane[i % 4] += w[i];
  return (lane[0] + lane[1]) + (lane[2] + lane[3]);
}

// Values whose sum depends on the order of additions (large and small magnitudes mixed).
std::vector<double> order_sensitive(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = (i % 3 == 0 ? 1e16 : 1.0) * std::sin(0.7 * double(i) + 0.3) + 1e-3 * double(i);
  }
  return w;
}

TEST(OrderedSum, FollowsTheDocumentedOrderBitForBitAtEveryLength) {
  for (std::size_t n = 0; n <= 70; ++n) {
    const std::vector<double> w = order_sensitive(n);
    EXPECT_EQ(ordered_sum(w), lanes_then_pairs(w)) << "n = " << n;
  }
}

TEST(OrderedSum, DiffersFromTheLeftToRightSumWhereTheOrderMatters) {
  // Shows the test above can fail: the naive order gives other bits on this input.
  const std::vector<double> w = order_sensitive(37);
  double naive = 0.0;
  for (double v : w) naive += v;
  EXPECT_NE(ordered_sum(w), naive);
}

TEST(OrderedSum, DotProductFollowsTheSameOrder) {
  for (std::size_t n = 0; n <= 70; ++n) {
    const std::vector<double> a = order_sensitive(n);
    std::vector<double> b(n), products(n);
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = 1.0 + 0.25 * double(i % 5);
      products[i] = a[i] * b[i];
    }
    EXPECT_EQ(ordered_dot(a, b), lanes_then_pairs(products)) << "n = " << n;
  }
}

TEST(OrderedSum, EmptyIsZero) {
  EXPECT_EQ(ordered_sum({}), 0.0);
  EXPECT_EQ(ordered_dot({}, {}), 0.0);
}

}  // namespace
}  // namespace morphox
