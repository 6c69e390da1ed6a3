// Rendering with harmonic coordinates: identity and affine poses (forward), inverse mapping.

#include <gtest/gtest.h>

#include <cmath>

#include "core/polygon.h"
#include "renderer/coordinates/harmonic.h"
#include "renderer/mesh/triangle_locator.h"
#include "renderer/raster/sampling.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "scene/scene_defaults.h"
#include "tests/renderer/coordinates/test_cages.h"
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

// Harmonic coordinates of a rectangle are the bilinear basis; P1 FEM approximates them to
// O(h²). Measured at the renderer's default mesh (scene defaults: spacing 16 px, tolerance
// 1.2e-3, graded corners) on a 160 × 96 px rectangle: 5.6e-4 at nodes and triangle centroids
// (2.9e-4 with the CGAL-refined mesh before the size-field mesher, whose interior was finer
// than the tolerance needs; 1.2e-3 with a plain spacing-8 mesh without tolerance
// refinement); asserted ≤ 7e-4.
TEST(HarmonicRender, RectangleIsBilinearToSecondOrderOnTheDefaultMesh) {
  const double w = 160.0, hgt = 96.0;
  const std::vector<Vec2> rectangle = {{0, 0}, {w, 0}, {w, hgt}, {0, hgt}};
  // The renderer's mesh at the scene defaults.
  Scene scene;
  scene.cage = rectangle;
  scene.coordinates.method = CoordinateMethod::harmonic;
  scene.coordinates.exterior = default_exterior(scene.coordinates.method);
  const RestMesh mesh = build_rest_mesh(rectangle, mesh_options_for(scene, int(w), int(hgt)));
  const std::vector<double> h = harmonic_coordinates(mesh, 4);
  auto bilinear = [&](Vec2 p, int i) {
    const double s = p.x / w, t = p.y / hgt;
    const double b[4] = {(1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t};
    return b[i];
  };
  double worst = 0.0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, std::abs(h[v * 4 + i] - bilinear(mesh.vertices[v], i)));
    }
  }
  for (const auto& tri : mesh.triangles) {
    const Vec2 c =
        (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]);
    for (int i = 0; i < 4; ++i) {
      const double value = (h[tri[0] * 4 + i] + h[tri[1] * 4 + i] + h[tri[2] * 4 + i]) / 3.0;
      worst = std::max(worst, std::abs(value - bilinear(c, i)));
    }
  }
  EXPECT_LE(worst, 7e-4);
  RecordProperty("max_error", coordinate_test::scientific(worst));
}

// The mesh of a harmonic scene (mesh_options_for: a-priori sizes only, graded at the reflex,
// obtuse and straight vertices where the solution is singular) gives coordinates within the
// seed workload's target, 1e-3, of a solve graded 4× finer (tolerance / 16, spacing 1 px: how
// the benchmark builds its references). Without the obtuse/straight grading the worst error
// was next to such a vertex.
TEST(HarmonicRender, SceneMeshIsWithinTheSeedTargetOfAFinerSolve) {
  // Vertex 1 is straight (180°), 4 reflex (250°), 6 and 7 obtuse (131°, 146°).
  const std::vector<Vec2> cage = {{0, 0},   {60, 0},   {120, 0},  {130, 70},
                                  {80, 60}, {50, 110}, {15, 100}, {-8, 50}};
  const std::size_t n = cage.size();
  Scene scene;
  scene.cage = cage;
  scene.coordinates.method = CoordinateMethod::harmonic;
  const MeshOptions options = mesh_options_for(scene, 140, 120);
  ASSERT_FALSE(options.refine_a_posteriori);
  MeshOptions fine;
  fine.spacing = 1.0;
  fine.min_spacing = 0.05;
  fine.tolerance = options.tolerance / 16.0;
  fine.grade_singular_vertices = true;
  const RestMesh mesh = build_rest_mesh(cage, options);
  const RestMesh reference_mesh = build_rest_mesh(cage, fine);
  const std::vector<double> h = harmonic_coordinates(mesh, n);
  const std::vector<double> reference = harmonic_coordinates(reference_mesh, n);
  const TriangleLocator locator(mesh), reference_locator(reference_mesh);
  double worst = 0.0;
  for (Vec2 p : coordinate_test::random_points(cage, 4000, 5)) {
    if (!coordinate_test::inside(cage, p)) continue;
    const std::vector<double> a = coordinate_test::evaluate(mesh, locator, h, n, p);
    const std::vector<double> b =
        coordinate_test::evaluate(reference_mesh, reference_locator, reference, n, p);
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  RecordProperty("nodes", int(mesh.vertices.size()));
  RecordProperty("reference_nodes", int(reference_mesh.vertices.size()));
  RecordProperty("max_error", coordinate_test::scientific(worst));
  EXPECT_LE(worst, 1e-3);
}
}  // namespace
}  // namespace morphox
