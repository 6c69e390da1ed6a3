#pragma once
/// Perceptual colour maps for data images (coordinate fields).

#include <array>

namespace morphox {

/// Viridis (matplotlib's default map), from a 9-entry table of its sRGB values at
/// t = 0, 1/8, …, 1 with linear interpolation in sRGB between entries.
/// - t: the value, clamped to [0, 1]; NaN maps to 0.
/// - returns linear-light RGB (ready for an Image, which stores linear light).
std::array<float, 3> viridis(double t);

/// sRGB-encoded value in [0, 1] → linear light (IEC 61966-2-1).
float srgb_to_linear(float encoded);

}  // namespace morphox
