#include "renderer/image/transfer_function.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

// The formulas and constants are those of OpenImageIO 2.4's fmath.h (fast_log2, fast_exp2,
// fast_pow_pos) and color.h (sRGB_to_linear, linear_to_sRGB, Rec709_to_linear), in the order
// of operations of its SSE code (multiply, then add: no fused multiply-add), which is what its
// colorconvert runs. tests/renderer/image/transfer_function_test.cpp compares them with OIIO
// over every 16-bit code value.

namespace morphox {
namespace {

// SSE max/min: the second operand when either is NaN, as _mm_max_ps / _mm_min_ps.
float sse_max(float a, float b) {
  return a > b ? a : b;
}
float sse_min(float a, float b) {
  return a < b ? a : b;
}

float fast_log2(float value) {
  const float x =
      sse_min(sse_max(value, std::numeric_limits<float>::min()), std::numeric_limits<float>::max());
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const int exponent = int(bits >> 23) - 127;
  const float f = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3f800000u) - 1.0f;
  const float f2 = f * f;
  const float f4 = f2 * f2;
  float hi = f * -0.00931049621349f + 0.05206469089414f;
  float lo = f * 0.47868480909345f + -0.72116591947498f;
  hi = f * hi + -0.13753123777116f;
  hi = f * hi + 0.24187369696082f;
  hi = f * hi + -0.34730547155299f;
  lo = f * lo + 1.442689881667200f;
  return ((f4 * hi) + (f * lo)) + float(exponent);
}

float fast_exp2(float value) {
  float x = sse_min(sse_max(value, -126.0f), 126.0f);
  const int m = int(x);  // truncation, as _mm_cvttps_epi32
  x -= float(m);
  x = 1.0f - (1.0f - x);  // crush denormals
  float r = 1.33336498402e-3f;
  r = x * r + 9.810352697968e-3f;
  r = x * r + 5.551834031939e-2f;
  r = x * r + 0.2401793301105f;
  r = x * r + 0.693144857883f;
  r = x * r + 1.0f;
  return std::bit_cast<float>(std::uint32_t(std::bit_cast<std::int32_t>(r) + (m << 23)));
}

float srgb_to_linear(float x) {
  return x <= 0.04045f ? x * (1.0f / 12.92f)
                       : fast_pow_positive(x * (1.0f / 1.055f) + 0.055f * (1.0f / 1.055f), 2.4f);
}

float rec709_to_linear(float x) {
  return x < 0.081f ? x * (1.0f / 4.5f) : std::pow((x + 0.099f) * (1.0f / 1.099f), 1.0f / 0.45f);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

float fast_pow_positive(float x, float y) {
  return fast_exp2(y * fast_log2(x));
}

float linear_to_srgb(float x) {
  return x <= 0.0031308f ? 12.92f * x : 1.055f * fast_pow_positive(x, 1.f / 2.4f) + -0.055f;
}

std::optional<TransferFunction> builtin_transfer_function(const std::string& name) {
  using Kind = TransferFunction::Kind;
  const std::string n = lower(name);
  // The names the OIIO module treats as linear without converting (image_io.cpp); another
  // spelling of gamma 1 ("Gamma1.00") goes through fast_pow_pos there, so here too.
  if (n == "linear" || n == "scene_linear" || n == "lin_srgb" || n == "raw" || n == "gamma1.0" ||
      n == "gamma1") {
    return TransferFunction{Kind::linear, 1.0f};
  }
  if (n == "srgb") return TransferFunction{Kind::srgb, 1.0f};
  if (n == "rec709") return TransferFunction{Kind::rec709, 1.0f};
  if (n.starts_with("gamma") && n.size() > 5) {
    // OIIO parses the number with strtof; anything after it makes the name unknown to us.
    const char* begin = n.c_str() + 5;
    char* end = nullptr;
    const float gamma = std::strtof(begin, &end);
    if (end != begin && *end == '\0' && std::isfinite(gamma) && gamma > 0.0f) {
      return TransferFunction{Kind::gamma, gamma};
    }
  }
  return std::nullopt;
}

float to_linear(const TransferFunction& f, float encoded) {
  switch (f.kind) {
    case TransferFunction::Kind::linear:
      return encoded;
    case TransferFunction::Kind::srgb:
      return srgb_to_linear(encoded);
    case TransferFunction::Kind::rec709:
      return rec709_to_linear(encoded);
    case TransferFunction::Kind::gamma:
      return fast_pow_positive(encoded, f.gamma);
  }
  return encoded;
}

}  // namespace morphox
