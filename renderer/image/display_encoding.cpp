#include "renderer/image/display_encoding.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/cancel.h"
#include "renderer/image/transfer_function.h"

namespace morphox {
namespace {

const std::array<std::uint8_t, 65536>& srgb8_table() {
  static const std::array<std::uint8_t, 65536> table = [] {
    std::array<std::uint8_t, 65536> t{};
    for (int i = 0; i < 65536; ++i) {
      const float srgb = linear_to_srgb(float(i) / 65535.0f);
      t[std::size_t(i)] = std::uint8_t(std::clamp(int(srgb * 255.0f + 0.5f), 0, 255));
    }
    return t;
  }();
  return table;
}

// OIIO's SSE float → uint16: round (half away from zero without SSE4), clamp to [0, 65535]
// with _mm_max_ps / _mm_min_ps semantics (NaN → 0), truncate.
std::uint16_t quantise16(float v) {
  float r = std::round(v * 65535.0f);
  r = r > 0.0f ? r : 0.0f;
  r = r < 65535.0f ? r : 65535.0f;
  return std::uint16_t(r);
}

}  // namespace

std::vector<std::uint8_t> to_display_srgb8(const Image& image) {
  // Raw pointers in locals: a byte store may alias anything, so through the vectors every
  // store would reload their data pointers (15.2 → 13.2 ms for a 1080p frame, which is ~9 % of
  // a PNG sequence's CPU time).
  const std::uint8_t* const table = srgb8_table().data();
  std::vector<std::uint8_t> out(image.pixels().size());
  std::uint8_t* const o = out.data();
  const float* const pixels = image.pixels().data();
  auto code = [table](float v) {
    // Also maps NaN to 0: the comparison is false. The index goes through int (the same value,
    // c · 65535 + ½ ∈ [½, 65535.5]): float → 64-bit unsigned is an instruction sequence.
    const float c = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
    return table[int(c * 65535.0f + 0.5f)];
  };
  const std::size_t count = image.pixels().size();
  for (std::size_t i = 0; i < count; i += 4) {
    const float* p = pixels + i;
    const float a = p[3] > 0.0f ? std::min(p[3], 1.0f) : 0.0f;
    if (a > 0.0f) {
      const float inv = p[3] == 1.0f ? 1.0f : 1.0f / p[3];  // the same value, without a division
      o[i] = code(p[0] * inv);
      o[i + 1] = code(p[1] * inv);
      o[i + 2] = code(p[2] * inv);
    } else {
      o[i] = o[i + 1] = o[i + 2] = 0;
    }
    o[i + 3] = std::uint8_t(a * 255.0f + 0.5f);
  }
  return out;
}

std::vector<std::uint16_t> to_display_srgb16(const Image& image, const std::atomic<bool>* cancel) {
  std::vector<std::uint16_t> out(image.pixels().size());
  for (std::size_t i = 0; i < image.pixels().size(); i += 4) {
    if (i % (4 << 16) == 0) throw_if_cancelled(cancel);
    const float* p = image.pixels().data() + i;
    const float a = p[3];
    for (int c = 0; c < 3; ++c) {
      const float straight = (a == 0.0f || a == 1.0f) ? p[c] : p[c] / a;
      out[i + std::size_t(c)] = quantise16(linear_to_srgb(straight));
    }
    out[i + 3] = quantise16(a);
  }
  return out;
}

}  // namespace morphox
