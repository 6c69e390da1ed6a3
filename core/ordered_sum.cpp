#include "core/ordered_sum.h"
#include "core/vector_clones.h"

namespace morphox {

MORPHOX_VECTOR_CLONES
double ordered_sum(std::span<const double> w) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= w.size(); i += 4) {
    s[0] += w[i];
    s[1] += w[i + 1];
    s[2] += w[i + 2];
    s[3] += w[i + 3];
  }
  for (; i < w.size(); ++i) s[i % 4] += w[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

MORPHOX_VECTOR_CLONES
double ordered_dot(std::span<const double> a, std::span<const double> b) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  const std::size_t n = a.size();
  for (; i + 4 <= n; i += 4) {
    s[0] += a[i] * b[i];
    s[1] += a[i + 1] * b[i + 1];
    s[2] += a[i + 2] * b[i + 2];
    s[3] += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s[i % 4] += a[i] * b[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

}  // namespace morphox
