#pragma once
/// The colour transfer functions of OpenImageIO's built-in colour spaces (linear, sRGB, Rec709,
/// GammaX.Y), computed as OIIO 2.4's colorconvert computes them, bit for bit, so that the
/// direct PNG/EXR path (direct_io.h) reads and writes the same values as the OIIO module.
/// OIIO evaluates sRGB and gamma with its `fast_pow_pos` approximation (relative error
/// < 1e-5), not powf; Rec709 with powf.

#include <optional>
#include <string>

namespace morphox {

struct TransferFunction {
  enum class Kind { linear, srgb, rec709, gamma };
  Kind kind = Kind::linear;
  float gamma = 1.0f;  ///< Kind::gamma: encoded = linear^(1/gamma)
};

/// The transfer function an OIIO built-in colour space name stands for (case-insensitive:
/// linear, scene_linear, lin_srgb, raw, sRGB, Rec709, GammaX.Y); nothing for any other name
/// (an OpenColorIO name, which needs the OIIO module).
std::optional<TransferFunction> builtin_transfer_function(const std::string& name);

/// Encoded value → linear light.
float to_linear(const TransferFunction& f, float encoded);

/// Linear light → sRGB code value in [0, 1] (values outside pass through the same formula).
float linear_to_srgb(float linear);

/// OIIO's fast_pow_pos(x, y) for x ≥ 0: 2^(y·log2 x) with its polynomial log2 and exp2.
float fast_pow_positive(float x, float y);

}  // namespace morphox
