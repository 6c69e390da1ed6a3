#pragma once
/// Reconstruction filters on a linear, premultiplied RGBA source. Positions are in source
/// pixel space (pixel (i, j) covers [i, i+1) × [j, j+1), centre at +0.5). Outside the image
/// the source is transparent black.

#include <algorithm>
#include <cstddef>

#include "renderer/image/image_view.h"
#include "morphox/vec2.h"
#include "morphox/image.h"
#include "renderer/raster/rgba.h"
#include "renderer/raster/source_box.h"
#include "morphox/settings.h"

namespace morphox {

// The filters are defined here so that the per-pixel loops that call them can inline them.
namespace sampling_detail {

inline void add_texel(ImageView s, long x, long y, float w, float out[4]) {
  if (x < 0 || y < 0 || x >= s.width || y >= s.height || w == 0.0f) return;
  const float* t = s.at(int(x), int(y));
  out[0] += w * t[0];
  out[1] += w * t[1];
  out[2] += w * t[2];
  out[3] += w * t[3];
}

// floor() for values already known to be in [−1, 2^31): a truncation and a compare, where
// std::floor would be a library call without SSE4.1.
inline long floor_small(double v) {
  const long i = long(v);
  return i - (v < double(i));
}

// The part of the unit box around `v` inside [0, size]: bilinear's fade at an image edge, which
// the filters that do not fade by themselves (ewa, adaptive) apply at the sample point.
inline float inside_fraction(double v, int size) {
  const double lo = std::min(1.0, std::max(0.0, v + 0.5));
  const double hi = std::min(1.0, std::max(0.0, double(size) + 0.5 - v));
  return float(lo * hi);
}

}  // namespace sampling_detail

/// The texel containing `p`.
inline void sample_nearest(ImageView source, Vec2 p, float out[4]) {
  out[0] = out[1] = out[2] = out[3] = 0.0f;
  if (!(p.x >= 0.0 && p.y >= 0.0 && p.x < source.width && p.y < source.height)) return;
  const float* t = source.at(int(p.x), int(p.y));
  out[0] = t[0];
  out[1] = t[1];
  out[2] = t[2];
  out[3] = t[3];
}

namespace sampling_detail {
// Two-lane vectors (GCC/Clang vector extension) for handling x and y in one instruction.
using Double2 = double __attribute__((vector_size(16)));
using Int2 = int __attribute__((vector_size(8)));
using Float2 = float __attribute__((vector_size(8)));

// The fraction of `uv` past `cell` (its truncation), as floats.
inline Float2 fraction_in(Double2 uv, Int2 cell) {
  return __builtin_convertvector(uv - __builtin_convertvector(cell, Double2), Float2);
}

// A position's cell and fraction along both axes, one conversion each.
struct CellSplit {
  Int2 cell;
  Float2 fraction;
};

// The split of coordinates ≥ 0, where truncation is floor.
inline CellSplit split_nonnegative(Double2 uv) {
  const Int2 cell = __builtin_convertvector(uv, Int2);
  return {cell, fraction_in(uv, cell)};
}
}  // namespace sampling_detail

/// Bilinear interpolation between the four texel centres around a position. A small value
/// with its bounds precomputed, so that per-pixel loops keep it in registers.
class BilinearSampler {
 public:
  explicit BilinearSampler(ImageView source)
      : source_(source),
        x_limit_(unsigned(std::max(source.width - 1, 0))),
        y_limit_(unsigned(std::max(source.height - 1, 0))) {}

  Rgba operator()(Vec2 p) const {
    using namespace sampling_detail;
    // Texel space shifted by +1 (p − 0.5 + 1): positions of the fast path are then positive,
    // where truncation is floor; both axes in one instruction each.
    const Double2 shifted = Double2{p.x, p.y} + 0.5;
    // Clamped so the conversion is defined: NaN (every comparison false) becomes −1, as does
    // anything left of the image; both then fail the fast path's test.
    const Double2 low = {-1.0, -1.0}, high = {double(1 << 30), double(1 << 30)};
    Double2 bounded = shifted >= low ? shifted : low;
    bounded = bounded <= high ? bounded : high;
    const Int2 cell = __builtin_convertvector(bounded, Int2);
    // Interior fast path: all four texels exist.
    if (unsigned(cell[0] - 1) < x_limit_ && unsigned(cell[1] - 1) < y_limit_) {
      return interpolate(shifted, cell);
    }
    return at_border(p.x - 0.5, p.y - 0.5);
  }

  /// Whether every position in `box` takes the interior fast path.
  bool interior(const SourceBox& box) const {
    return box.within(0.5, 0.5, double(x_limit_) + 0.5, double(y_limit_) + 0.5);
  }

  /// operator()(p) for a position in an interior() box, without its tests.
  Rgba inside(Vec2 p) const {
    using namespace sampling_detail;
    const Double2 shifted = Double2{p.x, p.y} + 0.5;
    return interpolate(shifted, __builtin_convertvector(shifted, Int2));
  }

 private:
  // The fast path at `shifted` (position + 0.5) in `cell` (its truncation, the texel + 1).
  Rgba interpolate(sampling_detail::Double2 shifted, sampling_detail::Int2 cell) const {
    const sampling_detail::Float2 t = sampling_detail::fraction_in(shifted, cell);
    const float* a = source_.at(cell[0] - 1, cell[1] - 1);
    const float* c = a + std::size_t(source_.width) * 4;
    const Rgba top = load_rgba(a) + t[0] * (load_rgba(a + 4) - load_rgba(a));
    const Rgba bottom = load_rgba(c) + t[0] * (load_rgba(c + 4) - load_rgba(c));
    return top + t[1] * (bottom - top);
  }

  // Positions whose 2 × 2 texels are not all inside: missing texels are transparent black.
  Rgba at_border(double u, double v) const {
    // Also rejects NaN: every comparison with it is false.
    if (!(u >= -1.0 && v >= -1.0 && u < source_.width && v < source_.height)) return Rgba{};
    const long x0 = sampling_detail::floor_small(u), y0 = sampling_detail::floor_small(v);
    const float tx = float(u - double(x0)), ty = float(v - double(y0));
    float out[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    sampling_detail::add_texel(source_, x0, y0, (1 - tx) * (1 - ty), out);
    sampling_detail::add_texel(source_, x0 + 1, y0, tx * (1 - ty), out);
    sampling_detail::add_texel(source_, x0, y0 + 1, (1 - tx) * ty, out);
    sampling_detail::add_texel(source_, x0 + 1, y0 + 1, tx * ty, out);
    return load_rgba(out);
  }

  ImageView source_;
  unsigned x_limit_, y_limit_;  // the fast path's bounds: x0 < width − 1, y0 < height − 1
};

inline Rgba bilinear_rgba(ImageView source, Vec2 p) {
  return BilinearSampler(source)(p);
}

inline void sample_bilinear(ImageView source, Vec2 p, float out[4]) {
  store_rgba(bilinear_rgba(source, p), out);
}

namespace sampling_detail {

// Catmull-Rom weights for the four texels around a point at fraction t past the second:
//   w = ½ (−t³ + 2t² − t,  3t³ − 5t² + 2,  −3t³ + 4t² + t,  t³ − t²),
// all four at once by Horner's rule (exact at t = 0: (0, 1, 0, 0)).
inline Rgba catmull_rom_weights(float t) {
  constexpr Rgba a = {-0.5f, 1.5f, -1.5f, 0.5f}, b = {1.0f, -2.5f, 2.0f, -0.5f};
  constexpr Rgba c = {-0.5f, 0.0f, 0.5f, 0.0f}, d = {0.0f, 1.0f, 0.0f, 0.0f};
  return ((a * t + b) * t + c) * t + d;
}

inline Rgba texel_or_clear(ImageView s, long x, long y) {
  if (x < 0 || y < 0 || x >= s.width || y >= s.height) return Rgba{};
  return load_rgba(s.at(int(x), int(y)));
}

inline Rgba min_rgba(Rgba a, Rgba b) {
  return a < b ? a : b;
}
inline Rgba max_rgba(Rgba a, Rgba b) {
  return a > b ? a : b;
}

// The Catmull-Rom sum over the 4 × 4 texels from (x0 − 1, y0 − 1), all inside the image, and
// in lo, hi the range of the 2 × 2 texels from (x0, y0). Always inlined: most of the default
// filter's per-pixel work.
[[gnu::always_inline]] inline Rgba catmull_rom_inside(ImageView s, long x0, long y0, Rgba wx,
                                                      Rgba wy, Rgba& lo, Rgba& hi) {
  const std::size_t stride = std::size_t(s.width) * 4;
  const float* row = s.at(int(x0 - 1), int(y0 - 1));
  auto next_line = [&] {
    const Rgba line = wx[0] * load_rgba(row) + wx[1] * load_rgba(row + 4) +
                      wx[2] * load_rgba(row + 8) + wx[3] * load_rgba(row + 12);
    row += stride;
    return line;
  };
  Rgba sum = wy[0] * next_line();  // not 0 + …: one addition fewer
  for (int j = 1; j < 4; ++j) sum += wy[j] * next_line();
  const float* a = s.at(int(x0), int(y0));
  const float* c = a + stride;
  lo = min_rgba(min_rgba(load_rgba(a), load_rgba(a + 4)), min_rgba(load_rgba(c), load_rgba(c + 4)));
  hi = max_rgba(max_rgba(load_rgba(a), load_rgba(a + 4)), max_rgba(load_rgba(c), load_rgba(c + 4)));
  return sum;
}

// The ringing clamp: each channel into [lo, hi], then colour at most alpha (a valid
// premultiplied value).
inline Rgba clamp_to_range(Rgba sum, Rgba lo, Rgba hi) {
  const Rgba r = min_rgba(max_rgba(sum, lo), hi);
  const Rgba alpha = {r[3], r[3], r[3], r[3]};
  return min_rgba(r, alpha);
}

}  // namespace sampling_detail

/// Bicubic: Catmull-Rom (B = 0, C = 1/2; interpolating, so exact at texel centres) over the
/// 4 × 4 texels around `p`, on premultiplied values (no dark fringes at alpha edges). Ringing
/// is clamped: each channel is kept within the range of the 2 × 2 texels around `p` (the
/// bilinear neighbourhood), and colour at most alpha, so the result is a valid premultiplied
/// value and overshoot at hard edges disappears.
inline Rgba bicubic_rgba(ImageView source, Vec2 p) {
  using namespace sampling_detail;
  const double u = p.x - 0.5, v = p.y - 0.5;
  if (!(u >= -1.0 && v >= -1.0 && u < source.width && v < source.height)) return Rgba{};
  const long x0 = floor_small(u), y0 = floor_small(v);
  const Rgba wx = catmull_rom_weights(float(u - double(x0)));
  const Rgba wy = catmull_rom_weights(float(v - double(y0)));
  Rgba sum{}, lo, hi;
  if (x0 >= 1 && y0 >= 1 && x0 + 2 < source.width && y0 + 2 < source.height) {
    sum = catmull_rom_inside(source, x0, y0, wx, wy, lo, hi);
  } else {
    for (int j = 0; j < 4; ++j) {
      Rgba line{};
      for (int i = 0; i < 4; ++i) line += wx[i] * texel_or_clear(source, x0 - 1 + i, y0 - 1 + j);
      sum += wy[j] * line;
    }
    const Rgba t00 = texel_or_clear(source, x0, y0), t10 = texel_or_clear(source, x0 + 1, y0);
    const Rgba t01 = texel_or_clear(source, x0, y0 + 1);
    const Rgba t11 = texel_or_clear(source, x0 + 1, y0 + 1);
    lo = min_rgba(min_rgba(t00, t10), min_rgba(t01, t11));
    hi = max_rgba(max_rgba(t00, t10), max_rgba(t01, t11));
  }
  return clamp_to_range(sum, lo, hi);
}

/// Dispatches on `filter`: nearest, bilinear or bicubic (ewa needs a footprint and a pyramid:
/// ewa_rgba in ewa.h; asking for it here throws std::invalid_argument).
void sample(const Image& source, Filter filter, Vec2 p, float out[4]);

}  // namespace morphox
