#pragma once
/// The adaptive filter (the default; docs/math.md §4.4): interpolation where the map does not
/// minify, filtering only along the directions in which it does.
///
/// For an output pixel whose canvas → source Jacobian is J⁻¹ (texels per output pixel), let
/// σ₁ ≥ σ₂ be its singular values (the semi-axes of the footprint ellipse of a unit output
/// pixel, in level-0 texels) and e₁ the major axis. Then
///   m = max(1, σ₂, σ₁ / kAdaptiveMaxAnisotropy)   the extent the pyramid level filters,
///   lod = log₂ m                                  levels ⌊lod⌋ and ⌊lod⌋ + 1, blended linearly
///                                                 over lod ∈ [¼, ¾] of an octave only
///                                                 ([½, ¾] for the first),
///   ℓ = sqrt(σ₁² − m²)                            the extent left along e₁ beyond it,
/// and the sample is Σₖ wₖ · interp(p + k·m·e₁) over the probes |k·m| < ℓ (one texel of the
/// level apart), with wₖ ∝ w((k·m / ℓ)²) (ewa.h's Gaussian, 0 at the rim) normalised to sum 1,
/// and interp the clamped Catmull-Rom interpolation (sampling.h's bicubic) for the centre p on
/// level 0 (crossfaded to bilinear as σ₁ grows from √2·m, where the side probes enter, to 2m)
/// and bilinear interpolation for the side probes and on coarser levels (OpenImageIO's
/// "smart bicubic"); beyond the image the Catmull-Rom repeats the edge texels and the bilinear
/// mirrors the image (the same within a texel of the edge); the image's own half-texel fade is
/// applied once, at p.
///
/// So where σ₁ ≤ 1 (identity, translation, rotation, magnification) the sample is the
/// interpolation of level 0 alone; it is exact on texel centres (where the Jacobian is a
/// signed permutation, fractions within kTexelCentreSnap of a centre are snapped onto it,
/// weights exactly 1 and 0). Past one texel
/// the probes along e₁ enter one by one with weight 0 (the first at σ₁ = √2·m) and the level
/// blend grows from 0 (from σ₂ = √2), so the filter changes continuously with the Jacobian: a
/// smooth change of squash shows no jump in sharpness, and neighbouring triangles differ only as
/// much as their Jacobians do.

#include <algorithm>
#include <array>
#include <cmath>

#include "renderer/image/image_view.h"
#include "morphox/vec2.h"
#include "morphox/image.h"
#include "renderer/raster/mip_pyramid.h"
#include "renderer/raster/rgba.h"
#include "renderer/raster/sampling.h"

namespace morphox {

/// Beyond this ratio of major to minor extent the minor one is widened (coarser level).
constexpr double kAdaptiveMaxAnisotropy = 8.0;
/// Probes on each side of the centre: ℓ/m < kAdaptiveMaxAnisotropy.
constexpr int kAdaptiveMaxProbes = int(kAdaptiveMaxAnisotropy);
/// Fractions of a texel this close to 0 or 1 are snapped to the texel centre (exactness at rest:
/// the mesh map is the identity only up to rounding, ~1e-10 texel).
constexpr double kTexelCentreSnap = 1.0 / 65536.0;
/// How far a Jacobian's entries may be from a signed permutation's 0 and ±1 for snapping.
constexpr double kLatticeJacobianTolerance = 1e-6;

/// Everything per-pixel filtering needs that depends only on the Jacobian (constant per mesh
/// triangle, so computed once per triangle).
struct AdaptiveFootprint {
  int level = 0;        ///< the finer of the two levels filtered
  float blend = 0.0f;   ///< weight of level + 1 (0: level only)
  double scale = 1.0;   ///< 2^−level: level-0 texels to `level` texels
  double step_x = 0.0;  ///< probe spacing m·e₁, level-0 texels
  double step_y = 0.0;
  int probes = 0;  ///< probes on each side of the centre (0: the centre alone)
  /// On level 0, the share of Catmull-Rom in the centre probe (the rest bilinear): 1 up to
  /// σ₁ = √2·m, where the first side probes enter, falling to 0 at σ₁ = 2m.
  float cubic = 1.0f;
  /// Whether fractions within kTexelCentreSnap of a texel centre snap onto it: where the
  /// Jacobian is (within kLatticeJacobianTolerance) a signed permutation, i.e. the map can take
  /// pixel centres onto texel centres (rest, integer translations, quarter turns, mirrors).
  /// Elsewhere a pixel landing that close to a centre is a coincidence the snap need not catch.
  bool snap = true;
  /// weight[k] for the probes at ±k (weight[0] the centre); Σ over all probes is 1.
  std::array<float, kAdaptiveMaxProbes + 1> weight{1.0f};

  /// Whether the sample is the interpolation of level 0 alone (no probes, no blend).
  bool interpolates() const { return level == 0 && probes == 0 && blend == 0.0f; }
};

/// The footprint for canvas → source Jacobian [[jxx, jxy], [jyx, jyy]] (∂x/∂p_x = (jxx, jyx),
/// ∂x/∂p_y = (jxy, jyy)) on a pyramid of `level_count` levels. Non-finite Jacobians give the
/// footprint of the identity.
AdaptiveFootprint adaptive_footprint(double jxx, double jxy, double jyx, double jyy,
                                     int level_count);

namespace adaptive_detail {

// Texel-centre coordinate → (first of the 4 taps + 1, fraction), snapped onto centres if `snap`.
inline long split_snapped(double u, bool snap, float& t) {
  const long i = sampling_detail::floor_small(u);
  const double f = u - double(i);
  if (!snap) {
    t = float(f);
    return i;
  }
  if (f < kTexelCentreSnap) {
    t = 0.0f;
    return i;
  }
  if (f > 1.0 - kTexelCentreSnap) {
    t = 0.0f;
    return i + 1;
  }
  t = float(f);
  return i;
}

inline long clamp_index(long i, int size) {
  return i < 0 ? 0 : (i >= size ? size - 1 : i);
}

/// The Catmull-Rom sum and 2 × 2 range for taps from (x0 − 1, y0 − 1) that leave the level, with
/// its edge texels repeated: out of line, as few pixels need it.
Rgba catmull_rom_at_edge(ImageView level, long x0, long y0, Rgba wx, Rgba wy, Rgba& lo, Rgba& hi);

}  // namespace adaptive_detail

namespace adaptive_detail {

// catmull_rom_edge_clamped below; `all_inside` (a constant where inlined) says that the caller
// knows every tap to lie inside the level, which saves the test.
[[gnu::always_inline]] inline Rgba catmull_rom_clamped(ImageView level, double u, double v,
                                                       bool snap, bool all_inside) {
  using namespace sampling_detail;
  float tx, ty;
  long x0, y0;
  if (all_inside && !snap) {
    // Here u, v ≥ 1: split_snapped's split without the snap (the same integers and fractions).
    const CellSplit split = split_nonnegative(Double2{u, v});
    x0 = split.cell[0], y0 = split.cell[1], tx = split.fraction[0], ty = split.fraction[1];
  } else {
    x0 = split_snapped(u, snap, tx);
    y0 = split_snapped(v, snap, ty);
  }
  // On a texel centre of a lattice map (snap) the texel itself, whatever its values; elsewhere
  // a fraction of exactly 0 is a coincidence, and the weights (0, 1, 0, 0) give the texel anyway
  // (for valid premultiplied values).
  if (snap && tx == 0.0f && ty == 0.0f) {
    if (all_inside) return load_rgba(level.at(int(x0), int(y0)));
    return load_rgba(
        level.at(int(clamp_index(x0, level.width)), int(clamp_index(y0, level.height))));
  }
  const Rgba wx = catmull_rom_weights(tx), wy = catmull_rom_weights(ty);
  Rgba sum, lo, hi;
  if (all_inside || (x0 >= 1 && y0 >= 1 && x0 + 2 < level.width && y0 + 2 < level.height)) {
    sum = catmull_rom_inside(level, x0, y0, wx, wy, lo, hi);
  } else {
    sum = catmull_rom_at_edge(level, x0, y0, wx, wy, lo, hi);
  }
  return clamp_to_range(sum, lo, hi);
}

}  // namespace adaptive_detail

/// Clamped Catmull-Rom at texel-centre coordinates (u, v) (= position − 0.5) of `level`, with
/// the edge texels repeated beyond it, for −1 ≤ u ≤ width and −1 ≤ v ≤ height (the centre of a
/// sample within half a texel of the image, as adaptive_rgba checks). With `snap`, on a texel
/// centre (after snapping) the texel itself; elsewhere sampling.h's bicubic: each channel within
/// the range of the 2 × 2 texels around the point, colour at most alpha (on an exact centre the
/// texel too, for a valid premultiplied one).
/// Always inlined: it is most of the per-pixel work of the default filter, and GCC would
/// otherwise call a function this size once per pixel.
[[gnu::always_inline]] inline Rgba catmull_rom_edge_clamped(ImageView level, double u, double v,
                                                            bool snap) {
  return adaptive_detail::catmull_rom_clamped(level, u, v, snap, false);
}

namespace adaptive_detail {

// Index i of a mirrored extension of [0, size) (half-sample symmetric: … 1 0 | 0 1 … size − 1 |
// size − 1 size − 2 …), for any i.
inline long mirror_index(long i, long size) {
  const long period = 2 * size;
  i %= period;
  if (i < 0) i += period;
  return i < size ? i : period - 1 - i;
}

// Bilinear interpolation at (u, v) with 0 ≤ u < width − 1 and 0 ≤ v < height − 1: the four
// texels exist.
[[gnu::always_inline]] inline Rgba bilinear_interior(ImageView level, double u, double v) {
  const sampling_detail::CellSplit split =
      sampling_detail::split_nonnegative(sampling_detail::Double2{u, v});
  const float tx = split.fraction[0], ty = split.fraction[1];
  const float* a = level.at(split.cell[0], split.cell[1]);
  const float* c = a + std::size_t(level.width) * 4;
  const Rgba top = load_rgba(a) + tx * (load_rgba(a + 4) - load_rgba(a));
  const Rgba bottom = load_rgba(c) + tx * (load_rgba(c + 4) - load_rgba(c));
  return top + ty * (bottom - top);
}

}  // namespace adaptive_detail

/// Bilinear interpolation at texel-centre coordinates (u, v) of `level`, mirrored beyond its
/// edges: what the side probes and the coarser levels read. Within a texel of the edge this
/// equals the edge texels repeated (catmull_rom_edge_clamped's extension); farther out, a
/// probe of a wide footprint reads the image near the edge, not the edge texels over and over,
/// which would pull the border pixels of a squashed texture towards its outermost texels.
inline Rgba bilinear_mirrored(ImageView level, double u, double v) {
  using adaptive_detail::mirror_index;
  // Bounded for the conversion; the mirror is periodic, so nothing is lost.
  constexpr double kBound = double(1 << 30);
  u = std::min(std::max(u, -kBound), kBound);
  v = std::min(std::max(v, -kBound), kBound);
  const long x0 = sampling_detail::floor_small(u), y0 = sampling_detail::floor_small(v);
  if (x0 >= 0 && y0 >= 0 && x0 + 1 < level.width && y0 + 1 < level.height) {
    return adaptive_detail::bilinear_interior(level, u, v);
  }
  const float tx = float(u - double(x0)), ty = float(v - double(y0));
  const int xa = int(mirror_index(x0, level.width)), xb = int(mirror_index(x0 + 1, level.width));
  const int ya = int(mirror_index(y0, level.height));
  const int yb = int(mirror_index(y0 + 1, level.height));
  const Rgba top = load_rgba(level.at(xa, ya)) +
                   tx * (load_rgba(level.at(xb, ya)) - load_rgba(level.at(xa, ya)));
  const Rgba bottom = load_rgba(level.at(xa, yb)) +
                      tx * (load_rgba(level.at(xb, yb)) - load_rgba(level.at(xa, yb)));
  return top + ty * (bottom - top);
}

namespace adaptive_detail {

// The probes of `f` on one level: centre (x, y) and spacing (sx, sy) in that level's texels.
// The side probes are bilinear; so is the centre on coarser levels, while on level 0
// (`finest`) it is the clamped Catmull-Rom, crossfaded to bilinear (f.cubic) as the side
// probes grow in. Each part enters with weight 0 (side probes, the coarser level's blend, the
// bilinear share of the centre), so the filter stays continuous: OpenImageIO's "smart bicubic"
// (bicubic where nothing is minified, bilinear where the footprint filters anyway) at a
// quarter of the texel reads per probe. A Catmull-Rom centre among bilinear side probes would
// alias more than either alone (docs/math.md §4.4), hence the crossfade.
// kInside: the caller knows every read to lie inside the level (MajorAxisSampler's interior
// boxes), which saves the mirror and the Catmull-Rom's edge rule: the same values.
template <bool kInside>
[[gnu::always_inline]] inline Rgba probe_level_at(ImageView level, const AdaptiveFootprint& f,
                                                  double x, double y, double sx, double sy,
                                                  bool finest) {
  const double u = x - 0.5, v = y - 0.5;
  const float cubic = finest ? f.cubic : 0.0f;
  auto bilinear = [](ImageView l, double a, double b) {
    if constexpr (kInside) {
      return bilinear_interior(l, a, b);
    } else {
      return bilinear_mirrored(l, a, b);
    }
  };
  Rgba sum;
  if (cubic == 0.0f) {
    sum = bilinear(level, u, v);
  } else {
    sum = catmull_rom_clamped(level, u, v, f.snap, kInside);
    if (cubic < 1.0f) sum += (1.0f - cubic) * (bilinear(level, u, v) - sum);
  }
  if (f.probes == 0) return sum;
  sum *= f.weight[0];
  // The side probes in pairs; usually the whole row lies inside the level, and then none needs
  // the mirror (the same values, fewer tests).
  auto add_side_probes = [&](auto bilinear) {  // a lambda each, so that both inline
    for (int k = 1; k <= f.probes; ++k) {
      const double dx = k * sx, dy = k * sy;
      sum += f.weight[std::size_t(k)] *
             (bilinear(level, u + dx, v + dy) + bilinear(level, u - dx, v - dy));
    }
  };
  const double reach_x = f.probes * std::abs(sx), reach_y = f.probes * std::abs(sy);
  if (kInside || (u - reach_x >= 0.0 && v - reach_y >= 0.0 && u + reach_x < level.width - 1 &&
                  v + reach_y < level.height - 1)) {
    add_side_probes([](ImageView l, double a, double b) { return bilinear_interior(l, a, b); });
  } else {
    add_side_probes([](ImageView l, double a, double b) { return bilinear_mirrored(l, a, b); });
  }
  return sum;
}

inline Rgba probe_level(ImageView level, const AdaptiveFootprint& f, double x, double y, double sx,
                        double sy, bool finest) {
  return probe_level_at<false>(level, f, x, y, sx, sy, finest);
}

/// The sample of a footprint that filters (probes or a level blend), before the edge fade: out
/// of line, so that the interpolation-only path below stays small enough to inline into the
/// renderers' pixel loops.
Rgba filtered_sample(const Image& source, const MipPyramid& pyramid, const AdaptiveFootprint& f,
                     Vec2 p);

}  // namespace adaptive_detail

namespace adaptive_detail {

// Whether `p` lies where the adaptive filter reads anything: beyond half a texel outside the
// image everything is transparent (also false for NaN).
inline bool within_reach(ImageView level0, Vec2 p) {
  return p.x > -0.5 && p.y > -0.5 && p.x < level0.width + 0.5 && p.y < level0.height + 0.5;
}

// `sample` faded at the image's edge: bilinear's fade of a unit texel box around p (exactly 1
// on every texel centre and from half a texel inside, which is tested first).
inline Rgba faded_at_edge(ImageView level0, Vec2 p, Rgba sample) {
  const double width = level0.width, height = level0.height;
  if (p.x >= 0.5 && p.y >= 0.5 && p.x <= width - 0.5 && p.y <= height - 0.5) return sample;
  const float fade = sampling_detail::inside_fraction(p.x, level0.width) *
                     sampling_detail::inside_fraction(p.y, level0.height);
  return fade < 1.0f ? fade * sample : sample;
}

// The sample of a footprint that filters, faded at the image's edge.
inline Rgba filtered_rgba(const Image& source, const MipPyramid& pyramid, ImageView level0,
                          const AdaptiveFootprint& f, Vec2 p) {
  if (!within_reach(level0, p)) return Rgba{};
  return faded_at_edge(level0, p, filtered_sample(source, pyramid, f, p));
}

}  // namespace adaptive_detail

/// The adaptive filter for a footprint that interpolates (AdaptiveFootprint::interpolates()):
/// the clamped Catmull-Rom of level 0 alone, what most pixels of a pose take. Calls nothing out
/// of line on its fast path, so that the pixel loops that use it keep their values in registers.
class CatmullRomSampler {
 public:
  CatmullRomSampler(ImageView level0, bool snap) : level0_(level0), snap_(snap) {}

  /// The premultiplied RGBA at source position `p` (source pixel space).
  [[gnu::always_inline]] Rgba operator()(Vec2 p) const {
    if (!adaptive_detail::within_reach(level0_, p)) return Rgba{};
    return adaptive_detail::faded_at_edge(
        level0_, p,
        adaptive_detail::catmull_rom_clamped(level0_, p.x - 0.5, p.y - 0.5, snap_, false));
  }

  /// Whether every position in `box` lies where neither the fade nor the Catmull-Rom's edge
  /// rule applies: inside(p) is then operator()(p).
  bool interior(const SourceBox& box) const {
    // Taps ⌊u⌋ − 1 … ⌊u⌋ + 2 at u = p − 0.5, one further for a fraction snapped up onto the
    // next centre.
    return box.within(1.5, 1.5, level0_.width - 2.5, level0_.height - 2.5);
  }

  /// operator()(p) for a position in an interior() box, without its tests.
  [[gnu::always_inline]] Rgba inside(Vec2 p) const {
    return adaptive_detail::catmull_rom_clamped(level0_, p.x - 0.5, p.y - 0.5, snap_, true);
  }

 private:
  ImageView level0_;
  bool snap_;
};

/// The adaptive filter for a footprint that filters on level 0 alone (side probes along the
/// major axis, no level blend; what the squashed pixels of a pose mostly take). Its fast path
/// for triangles well inside the image inlines the probes into the caller's pixel loop.
class MajorAxisSampler {
 public:
  MajorAxisSampler(const Image& source, const MipPyramid& pyramid, const AdaptiveFootprint& f)
      : source_(&source), pyramid_(&pyramid), level0_(source), footprint_(f) {}

  /// The premultiplied RGBA at source position `p` (source pixel space).
  Rgba operator()(Vec2 p) const {
    return adaptive_detail::filtered_rgba(*source_, *pyramid_, level0_, footprint_, p);
  }

  /// Whether every position in `box` lies where the fade does not apply and every read (the
  /// Catmull-Rom's taps as in CatmullRomSampler::interior, each probe's bilinear taps) lies
  /// inside the image: inside(p) is then operator()(p).
  bool interior(const SourceBox& box) const {
    const double reach_x = footprint_.probes * std::abs(footprint_.step_x);
    const double reach_y = footprint_.probes * std::abs(footprint_.step_y);
    return box.within(1.5 + reach_x, 1.5 + reach_y, level0_.width - 2.5 - reach_x,
                      level0_.height - 2.5 - reach_y);
  }

  /// operator()(p) for a position in an interior() box, without its tests.
  [[gnu::always_inline]] Rgba inside(Vec2 p) const {
    return adaptive_detail::probe_level_at<true>(level0_, footprint_, p.x, p.y, footprint_.step_x,
                                                 footprint_.step_y, true);
  }

 private:
  const Image* source_;
  const MipPyramid* pyramid_;
  ImageView level0_;
  AdaptiveFootprint footprint_;
};

/// The adaptive filter for one footprint, as the renderers' pixel loops call it: the source's
/// size and pixels held by value, so that they stay in registers across the loops' stores
/// (through a reference to the Image they would be re-read after every store of an int).
/// The forward renderer's band loop asks it to specialise() per triangle; the silhouette's
/// pixels and the inverse renderer call it directly.
class AdaptiveSampler {
 public:
  AdaptiveSampler(const Image& source, const MipPyramid& pyramid, const AdaptiveFootprint& f)
      : source_(&source), pyramid_(&pyramid), level0_(source), footprint_(f) {}

  /// The premultiplied RGBA at source position `p` (source pixel space).
  [[gnu::always_inline]] Rgba operator()(Vec2 p) const {
    if (footprint_.interpolates()) return CatmullRomSampler(level0_, footprint_.snap)(p);
    return adaptive_detail::filtered_rgba(*source_, *pyramid_, level0_, footprint_, p);
  }

  /// Calls use(sampler) with a sampler that gives the same samples as this one and has the
  /// fast path of source_box.h: the CatmullRomSampler for an interpolating footprint, the
  /// MajorAxisSampler for one that filters on level 0 alone, this sampler (without a fast
  /// path) for the rest. Each keeps the footprint's tests out of the caller's pixel loop, and
  /// the first two the out-of-line filtered path too.
  template <typename Use>
  [[gnu::always_inline]] void specialise(Use use) const {
    if (footprint_.interpolates()) {
      use(CatmullRomSampler(level0_, footprint_.snap));
    } else if (footprint_.level == 0 && footprint_.blend == 0.0f) {
      use(MajorAxisSampler(*source_, *pyramid_, footprint_));
    } else {
      use(*this);
    }
  }

 private:
  const Image* source_;
  const MipPyramid* pyramid_;
  ImageView level0_;
  AdaptiveFootprint footprint_;
};

/// The adaptive filter's premultiplied RGBA at source position `p` (source pixel space).
[[gnu::always_inline]] inline Rgba adaptive_rgba(const Image& source, const MipPyramid& pyramid,
                                                 const AdaptiveFootprint& f, Vec2 p) {
  return AdaptiveSampler(source, pyramid, f)(p);
}

}  // namespace morphox
