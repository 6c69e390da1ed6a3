#include "renderer/image/colour_map.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

// viridis at t = k/8, sRGB 8-bit (#440154 #472D7B #3B528B #2C728E #21908C #27AD81 #5DC863
// #AADC32 #FDE725).
constexpr unsigned char kViridis[9][3] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                                          {44, 114, 142}, {33, 144, 140}, {39, 173, 129},
                                          {93, 200, 99},  {170, 220, 50}, {253, 231, 37}};

}  // namespace

float srgb_to_linear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

std::array<float, 3> viridis(double t) {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  t = std::min(t, 1.0);
  const double x = t * 8.0;
  const int k = std::min(7, int(x));
  const double f = x - k;
  std::array<float, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double encoded = ((1.0 - f) * kViridis[k][c] + f * kViridis[k + 1][c]) / 255.0;
    rgb[c] = srgb_to_linear(float(encoded));
  }
  return rgb;
}

}  // namespace morphox
