#include "renderer/image/colour_map.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace morphox {
namespace {

using Srgb8 = unsigned char[3];

// viridis at t = k/8, sRGB 8-bit (#440154 #472D7B #3B528B #2C728E #21908C #27AD81 #5DC863
// #AADC32 #FDE725).
constexpr Srgb8 kViridis[9] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                               {44, 114, 142}, {33, 144, 140}, {39, 173, 129},
                               {93, 200, 99},  {170, 220, 50}, {253, 231, 37}};

// ColorBrewer RdBu-11 reversed, at t = −1 + k/5 (#053061 #2166AC #4393C3 #92C5DE #D1E5F0
// #F7F7F7 #FDDBC7 #F4A582 #D6604D #B2182B #67001F).
constexpr Srgb8 kBlueWhiteRed[11] = {{5, 48, 97},     {33, 102, 172},  {67, 147, 195},
                                     {146, 197, 222}, {209, 229, 240}, {247, 247, 247},
                                     {253, 219, 199}, {244, 165, 130}, {214, 96, 77},
                                     {178, 24, 43},   {103, 0, 31}};

// The table at u ∈ [0, 1] (clamped; NaN → `nan_at`), linear in sRGB between entries.
template <std::size_t N>
std::array<float, 3> from_table(const Srgb8 (&table)[N], double u, double nan_at) {
  if (std::isnan(u)) u = nan_at;
  u = std::clamp(u, 0.0, 1.0);
  const double x = u * double(N - 1);
  const int k = std::min(int(N) - 2, int(x));
  const double f = x - k;
  std::array<float, 3> rgb{};
  for (int c = 0; c < 3; ++c) {
    const double encoded = ((1.0 - f) * table[k][c] + f * table[k + 1][c]) / 255.0;
    rgb[c] = srgb_to_linear(float(encoded));
  }
  return rgb;
}

}  // namespace

float srgb_to_linear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

std::array<float, 3> viridis(double t) {
  return from_table(kViridis, t, 0.0);
}

std::array<float, 3> blue_white_red(double t) {
  return from_table(kBlueWhiteRed, 0.5 * (t + 1.0), 0.5);
}

}  // namespace morphox
