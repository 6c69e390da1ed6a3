#pragma once
/// Perceptual colour maps for data images (coordinate fields). Each map is a table of 8-bit
/// sRGB entries at equally spaced values, interpolated linearly in sRGB between entries, and
/// returns linear-light RGB (ready for an Image, which stores linear light).

#include <array>

namespace morphox {

/// Viridis (matplotlib's default map), from its sRGB values at t = 0, 1/8, …, 1.
/// - t: the value, clamped to [0, 1]; NaN maps to 0.
std::array<float, 3> viridis(double t);

/// A diverging map for signed data: ColorBrewer's RdBu (11 classes) reversed, so negative is
/// blue, zero is near-white (#F7F7F7) and positive is red.
/// - t: the value, clamped to [−1, 1]; NaN maps to 0 (white). −1 → #053061, +1 → #67001F.
std::array<float, 3> blue_white_red(double t);

/// sRGB-encoded value in [0, 1] → linear light (IEC 61966-2-1).
float srgb_to_linear(float encoded);

}  // namespace morphox
