#pragma once
/// Elliptical weighted average filtering (Heckbert 1989, MS thesis p. 59; docs/math.md §4.4) over a
/// mip pyramid. For an output pixel whose canvas → source Jacobian is J⁻¹ (columns ∂x/∂p_x and
/// ∂x/∂p_y, in source texels per output pixel), the footprint of a unit output pixel is the
/// ellipse dᵀ M⁻¹ d ≤ 1 with M = J⁻¹ J⁻ᵀ + I: the "+ I" adds a unit-texel reconstruction filter,
/// so the filter degenerates to a small Gaussian under magnification instead of to a point.
/// In Heckbert's notation (u_x, v_x) = ∂x/∂p_x, (u_y, v_y) = ∂x/∂p_y:
///   A = v_x² + v_y² + 1, B = −2(u_x v_x + u_y v_y), C = u_x² + u_y² + 1, F = AC − B²/4,
///   Q(du, dv) = A du² + B du dv + C dv², and texel weights w(Q/F) for Q < F with
///   w(q) = (e^{−2q} − e^{−2}) / (1 − e^{−2})   (a Gaussian, σ = half the ellipse radius,
///   shifted so that it falls to 0 at the ellipse's edge), normalised by Σ w.
/// Level choice: the ellipse's minor semi-axis r (of J⁻¹J⁻ᵀ, in level-0 texels) gives
/// lod = log2 r (0 when r ≤ 1); the two levels around lod are filtered and blended linearly
/// (level k uses M = J⁻¹J⁻ᵀ / 4^k + I). Bounds on cost: the anisotropy (major / minor axis) is
/// clamped to kEwaMaxAnisotropy by widening the minor axis, and the level is raised until the
/// ellipse covers at most kEwaMaxTexels texels.
/// Edges of the source: the average is over the texels inside the image only (renormalised),
/// then multiplied by the fraction of a unit texel box around the sample point that lies inside
/// the image — the fade bilinear filtering gives a constant image — so a constant image is
/// reproduced exactly up to half a texel from its edges and the source is transparent beyond
/// them, as for every filter.

#include <algorithm>
#include <array>
#include <cmath>

#include "morphox/vec2.h"
#include "morphox/image.h"
#include "renderer/raster/mip_pyramid.h"
#include "renderer/raster/rgba.h"
#include "renderer/raster/sampling.h"

namespace morphox {

constexpr double kEwaMaxAnisotropy = 16.0;
constexpr double kEwaMaxTexels = 256.0;

/// The ellipse at one level: q(du, dv) = a du² + b du dv + c dv² (= Q/F), texels with q < 1.
struct EwaEllipse {
  float a = 1.0f, b = 0.0f, c = 1.0f;
  float half_height = 1.0f;  ///< bounding-box half height, in this level's texels
  float half_width = 1.0f;   ///< bounding-box half width, in this level's texels
  /// Scan the whole bounding box (cheaper for round ellipses than solving each row's span).
  bool scan_box = true;
};

/// Everything per-pixel EWA needs that depends only on the Jacobian (constant per triangle of
/// the mesh map, so computed once per triangle).
struct EwaFootprint {
  int level = 0;       ///< the finer of the two levels filtered
  float blend = 0.0f;  ///< weight of level + 1 (0: level only)
  double scale = 1.0;  ///< 2^−level: level-0 texels to `level` texels
  EwaEllipse fine;     ///< at `level`
  EwaEllipse coarse;   ///< at `level + 1` (used when blend > 0)
};

/// The footprint for canvas → source Jacobian [[jxx, jxy], [jyx, jyy]] (source = J⁻¹ · canvas:
/// ∂x/∂p_x = (jxx, jyx), ∂x/∂p_y = (jxy, jyy)) on a pyramid with `level_count` levels.
/// Non-finite Jacobians give the footprint of the identity.
EwaFootprint ewa_footprint(double jxx, double jxy, double jyx, double jyy, int level_count);

namespace ewa_detail {

constexpr int kWeightTableSize = 256;
/// w(q) for q = (i + 0.5) / kWeightTableSize.
const std::array<float, kWeightTableSize>& weight_table();

// floor() and ceil() for texel coordinates (|v| < 2^62): a truncation and a compare, where
// std::floor / std::ceil are library calls without SSE4.1.
inline long floor_small(double v) {
  const long i = long(v);
  return i - long(v < double(i));
}
inline long ceil_small(double v) {
  const long i = long(v);
  return i + long(v > double(i));
}

// The weighted sum of one level's texels inside `e` around `p` (this level's texel units) and
// the sum of their weights; texels outside the level are left out.
inline Rgba filter_level(const Image& level, const EwaEllipse& e, double px, double py,
                         const float* weights, float& weight_sum) {
  Rgba sum{};
  float wsum = 0.0f;
  const double cy = py - 0.5, cx = px - 0.5;  // the point in texel-centre coordinates
  const long j0 = std::max(0L, ceil_small(cy - e.half_height));
  const long j1 = std::min(long(level.height()) - 1, floor_small(cy + e.half_height));
  auto accumulate_row = [&](long i0, long i1, float dv, float bdv, const float* texel) {
    float du = float(double(i0) - cx);
    // q along the row, updated incrementally: q(du + 1) = q(du) + a(2du + 1) + b dv.
    float q = (e.a * du + bdv) * du + e.c * dv * dv;
    for (long i = i0; i <= i1; ++i, texel += 4) {
      const int index = int(q * float(kWeightTableSize));
      if (index >= 0 && index < kWeightTableSize) {
        const float w = weights[index];
        wsum += w;
        sum += w * load_rgba(texel);
      }
      q += e.a * (2.0f * du + 1.0f) + bdv;
      du += 1.0f;
    }
  };
  if (e.scan_box) {
    const long i0 = std::max(0L, ceil_small(cx - e.half_width));
    const long i1 = std::min(long(level.width()) - 1, floor_small(cx + e.half_width));
    for (long j = j0; j <= j1; ++j) {
      const float dv = float(double(j) - cy);
      accumulate_row(i0, i1, dv, e.b * dv, level.at(0, int(j)) + 4 * i0);
    }
    weight_sum += wsum;
    return sum;
  }
  const float inv2a = 0.5f / e.a;
  for (long j = j0; j <= j1; ++j) {
    const float dv = float(double(j) - cy);
    // The row's span: a du² + (b dv) du + (c dv² − 1) < 0.
    const float bdv = e.b * dv;
    const float disc = bdv * bdv - 4.0f * e.a * (e.c * dv * dv - 1.0f);
    if (!(disc > 0.0f)) continue;
    const float root = std::sqrt(disc);
    const long i0 = std::max(0L, ceil_small(cx + double((-bdv - root) * inv2a)));
    const long i1 =
        std::min(long(level.width()) - 1, floor_small(cx + double((-bdv + root) * inv2a)));
    accumulate_row(i0, i1, dv, bdv, level.at(0, int(j)) + 4 * i0);
  }
  weight_sum += wsum;
  return sum;
}

}  // namespace ewa_detail

/// EWA-filtered premultiplied RGBA at source position `p` (source pixel space).
inline Rgba ewa_rgba(const Image& source, const MipPyramid& pyramid, const EwaFootprint& f,
                     Vec2 p) {
  // Beyond half a texel outside the image everything is transparent (also rejects NaN).
  if (!(p.x > -0.5 && p.y > -0.5 && p.x < source.width() + 0.5 && p.y < source.height() + 0.5)) {
    return Rgba{};
  }
  const float* weights = ewa_detail::weight_table().data();
  const double scale = f.scale;
  float wsum = 0.0f;
  Rgba sum = ewa_detail::filter_level(pyramid.level(source, f.level), f.fine, p.x * scale,
                                      p.y * scale, weights, wsum);
  Rgba result = wsum > 0.0f ? sum / wsum : Rgba{};
  if (f.blend > 0.0f) {
    float wsum1 = 0.0f;
    const Rgba sum1 =
        ewa_detail::filter_level(pyramid.level(source, f.level + 1), f.coarse, p.x * scale * 0.5,
                                 p.y * scale * 0.5, weights, wsum1);
    const Rgba coarse = wsum1 > 0.0f ? sum1 / wsum1 : Rgba{};
    result += f.blend * (coarse - result);
  }
  const float fade = sampling_detail::inside_fraction(p.x, source.width()) *
                     sampling_detail::inside_fraction(p.y, source.height());
  return fade < 1.0f ? fade * result : result;
}

}  // namespace morphox
