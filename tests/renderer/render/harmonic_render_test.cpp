// Rendering with harmonic coordinates: identity and affine poses (forward), inverse mapping.

#include <gtest/gtest.h>

#include <cmath>

#include "core/polygon.h"
#include "renderer/raster/sampling.h"
#include "renderer/render/frame_renderer.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::arrow_cage;
using testing::make_scene;
using testing::pattern_image;

Scene harmonic_scene(Mapping mapping, Filter filter) {
  Scene scene = make_scene(arrow_cage(), Exterior::clear, filter);
  scene.coordinates.method = CoordinateMethod::harmonic;
  scene.coordinates.mapping = mapping;
  return scene;
}

// (a x + b y + c, d x + e y + f): rotate 20°, scale 1.1, shift.
struct Affine2 {
  double a, b, c, d, e, f;
  Vec2 operator()(Vec2 p) const { return {a * p.x + b * p.y + c, d * p.x + e * p.y + f}; }
  Affine2 inverse() const {
    const double det = a * e - b * d;
    const double ia = e / det, ib = -b / det, id = -d / det, ie = a / det;
    return {ia, ib, -(ia * c + ib * f), id, ie, -(id * c + ie * f)};
  }
};
const Affine2 kAffine{1.1 * std::cos(0.35), -1.1 * std::sin(0.35) + 0.1, 9.0,
                      1.1 * std::sin(0.35), 1.1 * std::cos(0.35),        -6.0};

double distance_to_cage(const std::vector<Vec2>& cage, Vec2 p) {
  double d = 1e300;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 a = cage[i], e = cage[(i + 1) % cage.size()] - a;
    const double t = std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
    d = std::min(d, length(p - (a + t * e)));
  }
  return d;
}

TEST(HarmonicRender, IdentityPoseNearestReproducesTheSourceInsideTheCage) {
  const Scene scene = harmonic_scene(Mapping::forward, Filter::nearest);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  EXPECT_EQ(prepared.table.method, CoordinateMethod::harmonic);
  EXPECT_EQ(prepared.table.point_count, prepared.mesh.vertices.size());
  const Image out = render_pose(prepared, scene.cage);
  // Pixels the cage boundary crosses are antialiased (antialias_test.cpp); compare the others.
  const std::vector<float> coverage = render_coverage(prepared, scene.cage);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      const float covered = coverage[std::size_t(y) * 64 + x];
      if (covered != 0.0f && covered != 1.0f) continue;
      for (int c = 0; c < 4; ++c) {
        if (point_in_polygon(scene.cage, p)) {
          ASSERT_EQ(out.at(x, y)[c], prepared.source.at(x, y)[c]) << x << "," << y;
        } else if (distance_to_cage(scene.cage, p) > 1e-6) {
          ASSERT_EQ(out.at(x, y)[c], 0.0f) << x << "," << y;  // exterior: clear
        }
      }
    }
  }
}

void expect_affine_warp(const Scene& scene, double tolerance, int min_compared) {
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  std::vector<Vec2> pose;
  for (Vec2 v : scene.cage) pose.push_back(kAffine(v));
  const Image out = render_pose(prepared, pose);
  const std::vector<float> coverage = render_coverage(prepared, pose);
  const Affine2 source_from_canvas = kAffine.inverse();
  int compared = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 q{x + 0.5, y + 0.5};
      // Stay off the deformed cage's boundary: those pixels are antialiased.
      if (coverage[std::size_t(y) * 64 + x] < 1.0f) continue;
      float expected[4];
      sample_bilinear(prepared.source, source_from_canvas(q), expected);
      for (int c = 0; c < 4; ++c) {
        ASSERT_NEAR(out.at(x, y)[c], expected[c], tolerance) << x << "," << y;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, min_compared);
}

// Linear reproduction makes an affine pose the exact affine warp (up to solver round-off).
TEST(HarmonicRender, AffinePoseEqualsAnAffineWarpOfTheSource) {
  expect_affine_warp(harmonic_scene(Mapping::forward, Filter::bilinear), 1e-5, 1000);
}

// The inverse map of an affine pose is the inverse affine map: a per-frame solve on a mesh of
// the deformed cage reproduces it exactly too.
TEST(HarmonicRender, InverseMappingOfAnAffinePoseIsTheAffineWarp) {
  expect_affine_warp(harmonic_scene(Mapping::inverse, Filter::bilinear), 1e-5, 1000);
}

// Forward and inverse harmonic maps differ for non-affine poses but agree closely for a small
// non-affine perturbation (both are the identity plus a smooth harmonic offset to first order).
TEST(HarmonicRender, InverseAndForwardAgreeForASmallPose) {
  const Scene forward = harmonic_scene(Mapping::forward, Filter::bilinear);
  const Scene inverse = harmonic_scene(Mapping::inverse, Filter::bilinear);
  const PreparedScene pf = prepare_scene(forward, pattern_image(64, 48));
  const PreparedScene pi = prepare_scene(inverse, pattern_image(64, 48));
  Pose pose = forward.cage;
  pose[2] += Vec2{0.5, -0.3};
  const Image a = render_pose(pf, pose);
  const Image b = render_pose(pi, pose);
  double worst = 0.0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 q{x + 0.5, y + 0.5};
      if (!point_in_polygon(pose, q) || distance_to_cage(pose, q) < 1.0) continue;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, double(std::abs(a.at(x, y)[c] - b.at(x, y)[c])));
    }
  }
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace morphox
