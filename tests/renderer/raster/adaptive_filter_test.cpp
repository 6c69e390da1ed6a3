#include "renderer/raster/adaptive_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include "tests/test_support.h"

namespace morphox {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Uniform noise in [0, 1] per channel (opaque): every frequency up to the source's Nyquist.
Image noise_image(int width, int height, unsigned seed) {
  Image image(width, height);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = u(rng), p[1] = u(rng), p[2] = u(rng), p[3] = 1.0f;
    }
  }
  return image;
}

// The Jacobian (texels per output pixel) of a rotation by `angle` after scaling the axes by
// (sx, sy): columns ∂x/∂p_x, ∂x/∂p_y.
AdaptiveFootprint footprint_of(double sx, double sy, double angle, int levels) {
  const double c = std::cos(angle), s = std::sin(angle);
  return adaptive_footprint(c * sx, -s * sy, s * sx, c * sy, levels);
}

TEST(AdaptiveFilter, IdentityRotationAndMagnificationInterpolateLevelZeroAlone) {
  for (const double angle : {0.0, 0.3, kPi / 2, 2.0}) {
    for (const double scale : {1.0, 1.0 + 1e-12, 1.0 - 1e-9, 0.5, 0.01}) {
      const AdaptiveFootprint f = footprint_of(scale, scale, angle, 10);
      EXPECT_EQ(f.level, 0) << angle << " " << scale;
      EXPECT_EQ(f.blend, 0.0f) << angle << " " << scale;
      EXPECT_EQ(f.probes, 0) << angle << " " << scale;
      EXPECT_EQ(f.weight[0], 1.0f);
    }
  }
  // Stretched along one axis and not squashed along the other: still interpolation.
  const AdaptiveFootprint stretch = footprint_of(1.0, 0.25, 0.7, 10);
  EXPECT_EQ(stretch.level, 0);
  EXPECT_EQ(stretch.probes, 0);
  EXPECT_EQ(stretch.blend, 0.0f);
}

TEST(AdaptiveFilter, SquashAlongOneAxisProbesAlongItOnLevelZero) {
  const AdaptiveFootprint f = footprint_of(4.0, 1.0, 0.0, 10);
  EXPECT_EQ(f.level, 0);
  EXPECT_EQ(f.blend, 0.0f);
  // ℓ = sqrt(16 − 1) = 3.87, spacing 1: probes at ±1, ±2, ±3.
  EXPECT_EQ(f.probes, 3);
  EXPECT_NEAR(std::abs(f.step_x), 1.0, 1e-12);
  EXPECT_NEAR(f.step_y, 0.0, 1e-12);
  double total = f.weight[0];
  for (int k = 1; k <= f.probes; ++k) {
    total += 2.0 * f.weight[std::size_t(k)];
    EXPECT_LT(f.weight[std::size_t(k)], f.weight[std::size_t(k - 1)]);  // decreasing outwards
    EXPECT_GT(f.weight[std::size_t(k)], 0.0f);
  }
  EXPECT_NEAR(total, 1.0, 1e-6);
  // The same squash rotated probes along the rotated axis.
  const AdaptiveFootprint r = footprint_of(4.0, 1.0, 0.5, 10);
  EXPECT_NEAR(std::atan2(r.step_y, r.step_x), 0.5 - (r.step_x < 0 ? kPi : 0.0), 1e-9);
}

TEST(AdaptiveFilter, UniformSquashUsesTheLevelOfItsExtent) {
  const AdaptiveFootprint f = footprint_of(4.0, 4.0, 0.4, 10);
  EXPECT_EQ(f.level, 2);
  EXPECT_EQ(f.blend, 0.0f);
  EXPECT_EQ(f.probes, 0);
  // lod = log₂ 3 = 1.585: blended over the middle half of the octave, (0.585 − ¼) / ½.
  const AdaptiveFootprint g = footprint_of(3.0, 3.0, 0.0, 10);
  EXPECT_EQ(g.level, 1);
  EXPECT_NEAR(g.blend, (std::log2(3.0) - 1.25) / 0.5, 1e-6);
  // The first octave blends from lod ½ (σ = √2) to ¾ only.
  EXPECT_EQ(footprint_of(1.4, 1.4, 0.0, 10).blend, 0.0f);
  EXPECT_EQ(footprint_of(1.4, 1.4, 0.0, 10).level, 0);
  EXPECT_NEAR(footprint_of(std::exp2(0.625), std::exp2(0.625), 0.0, 10).blend, 0.5, 1e-6);
  // Near an integer lod, one level alone: 2^1.2 → level 1, 2^1.8 → level 2.
  EXPECT_EQ(footprint_of(std::exp2(1.2), std::exp2(1.2), 0.0, 10).blend, 0.0f);
  EXPECT_EQ(footprint_of(std::exp2(1.2), std::exp2(1.2), 0.0, 10).level, 1);
  EXPECT_EQ(footprint_of(std::exp2(1.8), std::exp2(1.8), 0.0, 10).blend, 0.0f);
  EXPECT_EQ(footprint_of(std::exp2(1.8), std::exp2(1.8), 0.0, 10).level, 2);
  // Capped by the pyramid's top level.
  const AdaptiveFootprint top = footprint_of(1e6, 1e6, 0.0, 4);
  EXPECT_EQ(top.level, 3);
  EXPECT_EQ(top.blend, 0.0f);
  // Anisotropy beyond the cap widens the minor extent: a coarser level, bounded probes.
  const AdaptiveFootprint thin = footprint_of(64.0, 1.0, 0.0, 12);
  EXPECT_EQ(thin.level, 3);  // 64 / 8
  EXPECT_LE(thin.probes, kAdaptiveMaxProbes);
  // Non-finite Jacobians: the identity's footprint.
  const AdaptiveFootprint bad = adaptive_footprint(std::nan(""), 0, 0, 1, 5);
  EXPECT_EQ(bad.level, 0);
  EXPECT_EQ(bad.probes, 0);
}

// The centre's Catmull-Rom share: 1 until the side probes enter (σ₁ = √2·m), 0 from σ₁ = 2m,
// linear in σ₁ between; the side probes have weight wherever it is below 1.
TEST(AdaptiveFilter, TheCentreCrossfadesToBilinearAsTheSideProbesEnter) {
  EXPECT_EQ(footprint_of(1.4, 1.0, 0.3, 10).cubic, 1.0f);
  EXPECT_EQ(footprint_of(1.4, 1.0, 0.3, 10).probes, 0);
  EXPECT_NEAR(footprint_of(1.7, 1.0, 0.3, 10).cubic, (2.0 - 1.7) / (2.0 - std::sqrt(2.0)), 1e-6);
  EXPECT_GT(footprint_of(1.7, 1.0, 0.3, 10).probes, 0);
  EXPECT_EQ(footprint_of(2.0, 1.0, 0.3, 10).cubic, 0.0f);
  EXPECT_EQ(footprint_of(5.0, 1.0, 0.3, 10).cubic, 0.0f);
  // Relative to the level's extent m: σ₂ = 3 (level 1 blended), σ₁ = 5 < 2m.
  EXPECT_GT(footprint_of(5.0, 3.0, 0.3, 10).cubic, 0.0f);
  for (double s = 1.0; s < 3.0; s += 0.01) {
    const AdaptiveFootprint f = footprint_of(s, 1.0, 0.3, 10);
    if (f.probes == 0) {
      EXPECT_EQ(f.cubic, 1.0f) << s;
    }
  }
}

// Snapping onto texel centres only where the map can take pixel centres onto them.
TEST(AdaptiveFilter, SnapsOnlyForSignedPermutationJacobians) {
  EXPECT_TRUE(adaptive_footprint(1, 0, 0, 1, 8).snap);
  EXPECT_TRUE(adaptive_footprint(1 + 1e-9, 1e-10, -1e-10, 1 - 1e-9, 8).snap);  // rest, rounded
  EXPECT_TRUE(adaptive_footprint(0, -1, 1, 0, 8).snap);                        // quarter turn
  EXPECT_TRUE(adaptive_footprint(-1, 0, 0, 1, 8).snap);                        // mirror
  EXPECT_FALSE(footprint_of(1.0, 1.0, 0.3, 8).snap);                           // rotation
  EXPECT_FALSE(footprint_of(0.5, 0.5, 0.0, 8).snap);                           // magnification
  EXPECT_FALSE(footprint_of(1.0 + 1e-4, 1.0, 0.0, 8).snap);
}

// The side probes' bilinear: mirrored beyond the edges (half-sample symmetric), which within a
// texel of the edge is the edge texel repeated.
TEST(AdaptiveFilter, BilinearProbesMirrorTheImageBeyondItsEdges) {
  EXPECT_EQ(adaptive_detail::mirror_index(-1, 5), 0);
  EXPECT_EQ(adaptive_detail::mirror_index(-3, 5), 2);
  EXPECT_EQ(adaptive_detail::mirror_index(5, 5), 4);
  EXPECT_EQ(adaptive_detail::mirror_index(7, 5), 2);
  EXPECT_EQ(adaptive_detail::mirror_index(10, 5), 0);
  EXPECT_EQ(adaptive_detail::mirror_index(-11, 5), 0);
  EXPECT_EQ(adaptive_detail::mirror_index(3, 1), 0);
  const Image image = noise_image(7, 5, 5);
  auto texel = [&](int x, int y) { return load_rgba(image.at(x, y)); };
  for (int c = 0; c < 4; ++c) {
    // Inside: plain bilinear.
    const Rgba mid = bilinear_mirrored(image, 2.25, 1.5);
    const Rgba expect = 0.5f * (0.75f * texel(2, 1) + 0.25f * texel(3, 1)) +
                        0.5f * (0.75f * texel(2, 2) + 0.25f * texel(3, 2));
    EXPECT_NEAR(mid[c], expect[c], 1e-6);
    // Within a texel outside: the edge texel.
    EXPECT_EQ(bilinear_mirrored(image, -0.6, 3.0)[c], texel(0, 3)[c]);
    EXPECT_EQ(bilinear_mirrored(image, 6.7, 0.0)[c], texel(6, 0)[c]);
    // Farther out: the mirror image, u = −2.5 ↔ 1.5, v = 6 ↔ 3.
    const Rgba far = bilinear_mirrored(image, -2.5, 6.0);
    EXPECT_NEAR(far[c], 0.5f * (texel(1, 3)[c] + texel(2, 3)[c]), 1e-6);
  }
}

// On texel centres (up to the rounding of a rest-pose mesh map) the filter returns the texel
// bit for bit, including edge texels and partly transparent ones.
TEST(AdaptiveFilter, ReturnsTheTexelExactlyOnTexelCentres) {
  const Image image = testing::pattern_image(13, 9);
  const MipPyramid pyramid = build_mip_pyramid(image);
  const AdaptiveFootprint f = footprint_of(1.0, 1.0, 0.0, pyramid.level_count());
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      for (const double e : {0.0, 1e-9, -1e-9}) {
        const Rgba s = adaptive_rgba(image, pyramid, f, {x + 0.5 + e, y + 0.5 - e});
        for (int c = 0; c < 4; ++c) ASSERT_EQ(s[c], image.at(x, y)[c]) << x << "," << y;
      }
      // Off the lattice (no snapping), exactly on a centre: the Catmull-Rom's weights are 1 and
      // 0, so a valid premultiplied texel comes back too.
      const AdaptiveFootprint magnified = footprint_of(0.7, 0.6, 0.3, pyramid.level_count());
      ASSERT_FALSE(magnified.snap);
      const Rgba s = adaptive_rgba(image, pyramid, magnified, {x + 0.5, y + 0.5});
      for (int c = 0; c < 4; ++c) ASSERT_EQ(s[c], image.at(x, y)[c]) << x << "," << y;
    }
  }
}

// Between centres under magnification: the clamped Catmull-Rom (sampling.h's bicubic) inside.
TEST(AdaptiveFilter, MagnificationIsTheClampedBicubicAwayFromTheEdges) {
  const Image image = noise_image(16, 16, 3);
  const MipPyramid pyramid = build_mip_pyramid(image);
  const AdaptiveFootprint f = footprint_of(0.5, 0.5, 0.2, pyramid.level_count());
  for (double y = 2.5; y < 14.0; y += 0.37) {
    for (double x = 2.5; x < 14.0; x += 0.41) {
      const Rgba a = adaptive_rgba(image, pyramid, f, {x, y});
      const Rgba b = bicubic_rgba(image, {x, y});
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(a[c], b[c], 1e-6) << x << "," << y;
    }
  }
}

// A constant image stays constant for every footprint away from the edges, and fades to
// transparent at the edge as bilinear does.
TEST(AdaptiveFilter, ReproducesAConstantImageForAnyFootprint) {
  Image image(40, 30);
  for (std::size_t i = 0; i < image.pixels().size(); i += 4) {
    image.pixels()[i] = 0.2f, image.pixels()[i + 1] = 0.4f, image.pixels()[i + 2] = 0.6f;
    image.pixels()[i + 3] = 0.8f;
  }
  const MipPyramid pyramid = build_mip_pyramid(image);
  for (const double sx : {0.5, 1.0, 1.7, 4.0, 9.0}) {
    for (const double sy : {0.5, 1.0, 2.5}) {
      const AdaptiveFootprint f = footprint_of(sx, sy, 0.3, pyramid.level_count());
      for (const Vec2 p : {Vec2{20.2, 15.1}, Vec2{0.6, 0.5}, Vec2{39.5, 29.4}, Vec2{3.3, 27.9}}) {
        const Rgba s = adaptive_rgba(image, pyramid, f, p);
        EXPECT_NEAR(s[0], 0.2f, 1e-6) << sx << " " << sy << " " << p.x;
        EXPECT_NEAR(s[3], 0.8f, 1e-6) << sx << " " << sy << " " << p.x;
      }
      // Half a texel outside: half the value (the edge fade), then nothing.
      EXPECT_NEAR(adaptive_rgba(image, pyramid, f, {0.0, 15.5})[3], 0.4f, 1e-6);
      EXPECT_EQ(adaptive_rgba(image, pyramid, f, {-0.6, 15.5})[3], 0.0f);
    }
  }
}

// Continuity in the Jacobian: a smooth sweep of the footprint through the transition (from
// magnification through σ = 1 to a 6× squash, isotropic and along one axis) changes the sample
// at every point by an amount that shrinks with the step — a jump would not.
TEST(AdaptiveFilter, TheSampleIsContinuousInTheJacobian) {
  const Image image = noise_image(96, 96, 7);
  const MipPyramid pyramid = build_mip_pyramid(image);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(30.0, 66.0);
  std::vector<Vec2> points(40);
  for (Vec2& p : points) p = {pos(rng), pos(rng)};
  for (const bool anisotropic : {false, true}) {
    auto largest_change = [&](double step) {
      double worst = 0.0;
      for (double s = 0.8; s < 6.0; s += step) {
        const double sy0 = anisotropic ? 1.0 : s, sy1 = anisotropic ? 1.0 : s + step;
        const AdaptiveFootprint f0 = footprint_of(s, sy0, 0.25, pyramid.level_count());
        const AdaptiveFootprint f1 = footprint_of(s + step, sy1, 0.25, pyramid.level_count());
        for (const Vec2 p : points) {
          const Rgba a = adaptive_rgba(image, pyramid, f0, p);
          const Rgba b = adaptive_rgba(image, pyramid, f1, p);
          for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a[c] - b[c])));
        }
      }
      return worst;
    };
    const double coarse = largest_change(1e-2), fine = largest_change(1e-3);
    SCOPED_TRACE(anisotropic ? "one axis" : "both axes");
    EXPECT_LT(coarse, 0.05);
    EXPECT_LT(fine, 0.25 * coarse);  // roughly linear in the step: no jump anywhere
  }
}

// Footprints of every kind specialise() tells apart: interpolating (off and on the lattice, where
// it snaps), filtering on level 0 with the Catmull-Rom crossfade and without, and blending levels.
std::vector<AdaptiveFootprint> footprints_of_every_kind(int levels) {
  return {footprint_of(0.9, 0.8, 0.3, levels), footprint_of(1.0, 1.0, 0.0, levels),
          footprint_of(1.7, 1.0, 0.3, levels), footprint_of(3.0, 1.0, 0.4, levels),
          footprint_of(3.0, 2.5, 0.2, levels)};
}

// specialise() hands over a sampler with the same samples: the CatmullRomSampler for an
// interpolating footprint, the MajorAxisSampler for one filtering on level 0 alone, the
// sampler itself else.
TEST(AdaptiveFilter, SpecialisedSamplerGivesTheSameSamples) {
  const Image image = noise_image(24, 20, 12);
  const MipPyramid pyramid = build_mip_pyramid(image);
  const std::vector<AdaptiveFootprint> footprints = footprints_of_every_kind(pyramid.level_count());
  ASSERT_GT(footprints[2].cubic, 0.0f);  // the kinds are what they say
  ASSERT_LT(footprints[2].cubic, 1.0f);
  ASSERT_EQ(footprints[3].cubic, 0.0f);
  ASSERT_GT(footprints[4].blend, 0.0f);
  std::vector<int> kinds;
  for (const AdaptiveFootprint& f : footprints) {
    const AdaptiveSampler sampler(image, pyramid, f);
    sampler.specialise([&](const auto& chosen) {
      using Chosen = std::decay_t<decltype(chosen)>;
      kinds.push_back(std::is_same_v<Chosen, CatmullRomSampler>  ? 0
                      : std::is_same_v<Chosen, MajorAxisSampler> ? 1
                                                                 : 2);
      // Positions on, near (where snapping applies) and off texel centres, beyond the image
      // and at its edges.
      for (double u = -1.0; u <= 25.0; u += 0.25) {
        for (double v = -1.0; v <= 21.0; v += 0.375) {
          for (const double near : {0.0, 1e-7, -1e-7}) {
            const Vec2 p{u + near, v - near};
            const Rgba a = sampler(p), b = chosen(p);
            for (int c = 0; c < 4; ++c) ASSERT_EQ(a[c], b[c]) << p.x << "," << p.y;
          }
        }
      }
    });
  }
  EXPECT_EQ(kinds, (std::vector<int>{0, 0, 1, 1, 2}));
}

// inside() of every specialised sampler is the sampler itself wherever interior() accepts a
// box, texel centres included; interior() refuses boxes whose reads (the Catmull-Rom's taps 2
// texels out, the probes' farther) or fade would reach the image's edge.
TEST(AdaptiveFilter, InsideMatchesTheSamplerOnInteriorBoxes) {
  const Image image = noise_image(24, 20, 11);
  const MipPyramid pyramid = build_mip_pyramid(image);
  for (const AdaptiveFootprint& f : footprints_of_every_kind(pyramid.level_count())) {
    const AdaptiveSampler sampler(image, pyramid, f);
    sampler.specialise([&](const auto& chosen) {
      if constexpr (requires { chosen.inside(Vec2{}); }) {
        const double reach_x = f.probes * std::abs(f.step_x);
        const double reach_y = f.probes * std::abs(f.step_y);
        int accepted = 0;
        for (double x0 = -1.0; x0 <= 24.0; x0 += 0.37) {
          for (double y0 = -1.0; y0 <= 20.0; y0 += 0.41) {
            const SourceBox box{{x0, y0}, {x0 + 1.1, y0 + 0.7}};
            if (!chosen.interior(box)) continue;
            ++accepted;
            ASSERT_TRUE(box.low.x > 1.5 + reach_x && box.low.y > 1.5 + reach_y &&
                        box.high.x < 24 - 2.5 - reach_x && box.high.y < 20 - 2.5 - reach_y)
                << x0 << "," << y0;
            for (double u = box.low.x; u <= box.high.x; u += 0.09) {
              for (double v = box.low.y; v <= box.high.y; v += 0.07) {
                const Rgba a = sampler({u, v}), b = chosen.inside({u, v});
                for (int c = 0; c < 4; ++c) ASSERT_EQ(a[c], b[c]) << u << "," << v;
              }
            }
            // Texel centres too, where the snapped path reads one texel.
            const Vec2 centre{std::floor(box.low.x) + 1.5, std::floor(box.low.y) + 1.5};
            if (centre.x <= box.high.x && centre.y <= box.high.y) {
              const Rgba a = sampler(centre), b = chosen.inside(centre);
              for (int c = 0; c < 4; ++c) ASSERT_EQ(a[c], b[c]);
            }
          }
        }
        EXPECT_GT(accepted, 10) << "footprint probes " << f.probes << " cubic " << f.cubic;
      }
    });
  }
}

}  // namespace
}  // namespace morphox
