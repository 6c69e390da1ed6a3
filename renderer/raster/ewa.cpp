#include "renderer/raster/ewa.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The ellipse dᵀ M⁻¹ d < 1 for the symmetric M = [[m00, m01], [m01, m11]] (texels²):
// q = dᵀ M⁻¹ d = (m11 du² − 2 m01 du dv + m00 dv²) / det M, i.e. Heckbert's A, B, C over F.
EwaEllipse ellipse_from(double m00, double m01, double m11) {
  const double det = m00 * m11 - m01 * m01;
  EwaEllipse e;
  e.a = float(m11 / det);
  e.b = float(-2.0 * m01 / det);
  e.c = float(m00 / det);
  e.half_height = float(std::sqrt(m11));
  e.half_width = float(std::sqrt(m00));
  // The box holds 4·sqrt(m00·m11) / (π·sqrt(det)) times the ellipse's texels; scan it whole
  // while that is small, else solve each row's span.
  e.scan_box = std::sqrt(m00 * m11) <= 1.5 * std::sqrt(det);
  return e;
}

}  // namespace

namespace ewa_detail {

const std::array<float, kWeightTableSize>& weight_table() {
  static const std::array<float, kWeightTableSize> table = [] {
    std::array<float, kWeightTableSize> t{};
    const double floor_value = std::exp(-2.0);
    for (int i = 0; i < kWeightTableSize; ++i) {
      const double q = (i + 0.5) / kWeightTableSize;
      t[std::size_t(i)] = float((std::exp(-2.0 * q) - floor_value) / (1.0 - floor_value));
    }
    return t;
  }();
  return table;
}

}  // namespace ewa_detail

EwaFootprint ewa_footprint(double jxx, double jxy, double jyx, double jyy, int level_count) {
  // M0 = J⁻¹ J⁻ᵀ: the image of the unit output pixel disc, in level-0 texels².
  double m00 = jxx * jxx + jxy * jxy;
  double m01 = jxx * jyx + jxy * jyy;
  double m11 = jyx * jyx + jyy * jyy;
  if (!(std::isfinite(m00) && std::isfinite(m01) && std::isfinite(m11))) m00 = m11 = 1, m01 = 0;
  // Eigenvalues (squared semi-axes) and the minor axis direction.
  const double half_trace = 0.5 * (m00 + m11);
  const double spread = std::sqrt(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01);
  const double major = half_trace + spread;
  double minor = std::max(0.0, half_trace - spread);
  const double min_minor = major / (kEwaMaxAnisotropy * kEwaMaxAnisotropy);
  if (minor < min_minor) {
    // Widen along the minor axis: M0 += (min_minor − minor) · e eᵀ.
    double ex = m01, ey = minor - m00;  // (M0 − minor·I) e = 0
    if (std::abs(ex) + std::abs(ey) < 1e-300) ex = m00 <= m11 ? 1.0 : 0.0, ey = 1.0 - ex;
    const double norm2 = ex * ex + ey * ey, grow = (min_minor - minor) / norm2;
    m00 += grow * ex * ex;
    m01 += grow * ex * ey;
    m11 += grow * ey * ey;
    minor = min_minor;
  }
  const int top = level_count - 1;
  double lod = minor > 1.0 ? 0.5 * std::log2(minor) : 0.0;
  // Texel budget: the ellipse at level k covers about π·sqrt(det(M0/4^k + I)) texels.
  auto texels_at = [&](double k) {
    const double s = std::exp2(-2.0 * k);
    const double a = m00 * s + 1.0, b = m01 * s, c = m11 * s + 1.0;
    return kPi * std::sqrt(a * c - b * b);
  };
  while (lod < top && texels_at(std::floor(lod)) > kEwaMaxTexels) lod = std::floor(lod) + 1.0;
  lod = std::min(lod, double(top));
  EwaFootprint f;
  f.level = int(std::floor(lod));
  f.blend = f.level < top ? float(lod - f.level) : 0.0f;
  f.scale = std::ldexp(1.0, -f.level);
  auto at_level = [&](int k) {
    const double s = std::exp2(-2.0 * k);
    return ellipse_from(m00 * s + 1.0, m01 * s, m11 * s + 1.0);
  };
  f.fine = at_level(f.level);
  if (f.blend > 0.0f) f.coarse = at_level(f.level + 1);
  return f;
}

}  // namespace morphox
