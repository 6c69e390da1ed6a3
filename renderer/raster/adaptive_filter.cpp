#include "renderer/image/image_view.h"
#include "renderer/raster/adaptive_filter.h"

#include <cmath>

namespace morphox {
namespace {

// Level blends and lods below this are dropped: at rest the Jacobian is the identity only up to
// rounding, and a blend of 1e-12 towards the next level would move exact texels by as much.
constexpr double kNegligibleBlend = 1e-6;

// Within each octave of lod the blend towards the coarser level runs from 0 to 1 over
// [kBlendStart, kBlendEnd], linearly; outside it one level alone is read (half the cost where
// lod is near an integer, at most 2^¼ = 1.19× under- or over-filtering there). The first
// octave starts later, at σ₂ = √2: up to there interpolation alone does not visibly alias
// (bilinear's and bicubic's limit, docs/scene-format.md), and most pixels of a pose that
// squashes a little stay at one interpolation.
constexpr double kBlendStart = 0.25, kFirstBlendStart = 0.5, kBlendEnd = 0.75;

}  // namespace

AdaptiveFootprint adaptive_footprint(double jxx, double jxy, double jyx, double jyy,
                                     int level_count) {
  AdaptiveFootprint f;
  auto near = [](double value, double target) {
    return std::abs(std::abs(value) - target) <= kLatticeJacobianTolerance;
  };
  f.snap = (near(jxx, 1) && near(jyy, 1) && near(jxy, 0) && near(jyx, 0)) ||
           (near(jxy, 1) && near(jyx, 1) && near(jxx, 0) && near(jyy, 0));
  // J⁻¹J⁻ᵀ: its eigenvalues are σ₁², σ₂².
  const double m00 = jxx * jxx + jxy * jxy;
  const double m01 = jxx * jyx + jxy * jyy;
  const double m11 = jyx * jyx + jyy * jyy;
  if (!(std::isfinite(m00) && std::isfinite(m01) && std::isfinite(m11))) return f;
  const double half_trace = 0.5 * (m00 + m11);
  const double spread2 = 0.25 * (m00 - m11) * (m00 - m11) + m01 * m01;
  // σ₁² = half_trace + sqrt(spread2) ≤ 2: level 0 alone, no probes, no blend (below). Most
  // triangles of a pose, and triangles are small (~10 pixels at 1080p), so this is decided
  // without a square root.
  if (half_trace <= 2.0 && spread2 <= (2.0 - half_trace) * (2.0 - half_trace)) return f;
  const double spread = std::sqrt(spread2);
  const double major2 = half_trace + spread;
  const double minor2 = std::max(0.0, half_trace - spread);
  const double major = std::sqrt(major2);
  const double extent = std::max({1.0, std::sqrt(minor2), major / kAdaptiveMaxAnisotropy});

  const int top = level_count - 1;
  // Below lod ½ (extent < √2) level 0 alone and no blend, as below, without the logarithm.
  if (extent * extent >= 2.0) {
    double lod = std::min(std::log2(extent), double(top));
    if (lod < kNegligibleBlend) lod = 0.0;
    f.level = int(std::floor(lod));
    // The two levels are blended over part of each octave only (kBlendStart … kBlendEnd).
    const double start = f.level == 0 ? kFirstBlendStart : kBlendStart;
    const double blend = std::clamp((lod - f.level - start) / (kBlendEnd - start), 0.0, 1.0);
    if (blend >= 1.0 && f.level < top) {
      f.level += 1;
    } else if (f.level < top && blend >= kNegligibleBlend) {
      f.blend = float(blend);
    }
    f.scale = std::ldexp(1.0, -f.level);
  }

  // Along the major axis, the extent beyond what the level filters.
  const double reach2 = major2 - extent * extent;
  const double spacing = extent;                // one texel of the level
  if (!(reach2 > spacing * spacing)) return f;  // no probe besides the centre has weight
  const double reach = std::sqrt(reach2);
  // Unit major axis: an eigenvector of J⁻¹J⁻ᵀ for major2, from the row of M − major2·I that
  // gives the larger one (the better conditioned; they are parallel). Here major2 > minor2, so
  // at least one is non-zero.
  double ex = m01, ey = major2 - m00;
  if (std::abs(major2 - m11) + std::abs(m01) > std::abs(ex) + std::abs(ey)) {
    ex = major2 - m11, ey = m01;
  }
  double norm = std::sqrt(ex * ex + ey * ey);
  if (!(norm > 1e-150 && norm < 1e150)) norm = std::hypot(ex, ey);  // squares out of range
  f.step_x = spacing * ex / norm;
  f.step_y = spacing * ey / norm;
  f.probes = std::min(kAdaptiveMaxProbes, int(std::ceil(reach / spacing)) - 1);
  // The centre's Catmull-Rom share: 1 at σ₁ = √2·m (reach = spacing, the first probe's onset),
  // 0 from σ₁ = 2m.
  f.cubic = float(std::clamp((2.0 - major / extent) / (2.0 - std::sqrt(2.0)), 0.0, 1.0));
  // Probe weights: ewa.h's w(q) = (e^{−2q} − e^{−2}) / (1 − e^{−2}) (a Gaussian shifted to reach 0
  // at the rim) at q = (k·spacing / reach)² = c·k²; e^{−2c·k²} = a^{k²} with a = e^{−2c},
  // by a^{k²} = a^{(k−1)²} · a^{2k−1}, one exponential per triangle instead of one per probe.
  const double ratio = spacing / reach;
  const double a = std::exp(-2.0 * ratio * ratio), floor_value = std::exp(-2.0);
  double total = 1.0, power = 1.0, factor = a;
  double w[kAdaptiveMaxProbes + 1] = {1.0};
  for (int k = 1; k <= f.probes; ++k) {
    power *= factor;  // a^{k²}
    factor *= a * a;  // a^{2k+1}
    w[k] = std::max(0.0, (power - floor_value) / (1.0 - floor_value));
    total += 2.0 * w[k];
  }
  for (int k = 0; k <= f.probes; ++k) f.weight[std::size_t(k)] = float(w[k] / total);
  return f;
}

namespace adaptive_detail {

Rgba catmull_rom_at_edge(ImageView level, long x0, long y0, Rgba wx, Rgba wy, Rgba& lo, Rgba& hi) {
  int xs[4], ys[4];
  for (int k = 0; k < 4; ++k) {
    xs[k] = int(clamp_index(x0 - 1 + k, level.width));
    ys[k] = int(clamp_index(y0 - 1 + k, level.height));
  }
  Rgba sum{};
  for (int j = 0; j < 4; ++j) {
    Rgba line{};
    for (int i = 0; i < 4; ++i) line += wx[i] * load_rgba(level.at(xs[i], ys[j]));
    sum += wy[j] * line;
  }
  using sampling_detail::max_rgba, sampling_detail::min_rgba;
  const Rgba t00 = load_rgba(level.at(xs[1], ys[1])), t10 = load_rgba(level.at(xs[2], ys[1]));
  const Rgba t01 = load_rgba(level.at(xs[1], ys[2])), t11 = load_rgba(level.at(xs[2], ys[2]));
  lo = min_rgba(min_rgba(t00, t10), min_rgba(t01, t11));
  hi = max_rgba(max_rgba(t00, t10), max_rgba(t01, t11));
  return sum;
}

Rgba filtered_sample(const Image& source, const MipPyramid& pyramid, const AdaptiveFootprint& f,
                     Vec2 p) {
  const double s = f.scale;
  Rgba result = probe_level(pyramid.level(source, f.level), f, p.x * s, p.y * s, f.step_x * s,
                            f.step_y * s, f.level == 0);
  if (f.blend > 0.0f) {
    const double s1 = 0.5 * s;
    const Rgba coarse = probe_level(pyramid.level(source, f.level + 1), f, p.x * s1, p.y * s1,
                                    f.step_x * s1, f.step_y * s1, false);
    result += f.blend * (coarse - result);
  }
  return result;
}

}  // namespace adaptive_detail

}  // namespace morphox
