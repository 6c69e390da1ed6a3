#pragma once
/// Linear premultiplied float RGBA → straight-alpha sRGB integers, as written to PNG, TIFF and
/// JPEG frames: the alpha is divided out before the sRGB transfer function (transfer_function.h),
/// and the values are quantised as OpenImageIO 2.4 quantises them.

#include <atomic>
#include <cstdint>
#include <vector>

#include "morphox/image.h"

namespace morphox {

/// 8-bit: through a table of 65536 linear values (quantising linear light to 1/65535 moves the
/// sRGB result by < 0.05 of an 8-bit step, even in the darkest values). NaN becomes 0.
std::vector<std::uint8_t> to_display_srgb8(const Image& image);

/// 16-bit: each value converted exactly (unpremultiplied by division where 0 < alpha ≠ 1, then
/// linear_to_srgb, then round(v · 65535) clamped), as OIIO's unpremult, colorconvert and
/// float → uint16 conversion do. A power per value (a second or more for an 8K frame): `cancel`
/// (core/cancel.h) is polled every 65536 pixels; set, Cancelled.
std::vector<std::uint16_t> to_display_srgb16(const Image& image,
                                             const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
