// Antialiased silhouettes: exact pixel coverage where the drawn region's boundary crosses a
// pixel (render_coverage and the RGBA alpha), for every method, mapping and exterior setting,
// and the feather.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/render/frame_renderer.h"
#include "scene/scene_io.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::make_scene;

Image opaque_white(int width, int height) {
  Image image(width, height);
  for (float& v : image.pixels()) v = 1.0f;
  return image;
}

// Area of polygon ∩ [x, x+1] × [y, y+1]: Sutherland–Hodgman against the (convex) pixel, then
// the shoelace formula (exact for any simple polygon).
double pixel_area(const std::vector<Vec2>& polygon, int x, int y) {
  std::vector<Vec2> poly = polygon;
  auto clip = [&](auto inside, auto cross_point) {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      if (inside(b)) {
        if (!inside(a)) out.push_back(cross_point(a, b));
        out.push_back(b);
      } else if (inside(a)) {
        out.push_back(cross_point(a, b));
      }
    }
    poly = out;
  };
  auto at_x = [](double cx) {
    return [cx](Vec2 a, Vec2 b) { return Vec2{cx, a.y + (b.y - a.y) * (cx - a.x) / (b.x - a.x)}; };
  };
  auto at_y = [](double cy) {
    return [cy](Vec2 a, Vec2 b) { return Vec2{a.x + (b.x - a.x) * (cy - a.y) / (b.y - a.y), cy}; };
  };
  clip([&](Vec2 p) { return p.x >= x; }, at_x(x));
  clip([&](Vec2 p) { return p.x <= x + 1; }, at_x(x + 1));
  clip([&](Vec2 p) { return p.y >= y; }, at_y(y));
  clip([&](Vec2 p) { return p.y <= y + 1; }, at_y(y + 1));
  return std::abs(signed_area(poly));
}

// A cage whose top edge cuts the 64 × 64 canvas at a slant; its other edges lie off the canvas,
// so inside the canvas the drawn region is the half-plane below that edge.
const std::vector<Vec2> kHalfPlane = {{-20, 10.3}, {84, 37.9}, {84, 90}, {-20, 90}};

void expect_exact_coverage(const Scene& scene, const Pose& pose, const std::vector<Vec2>& region,
                           int width, int height) {
  const PreparedScene prepared = prepare_scene(scene, opaque_white(64, 64));
  const std::vector<float> coverage = render_coverage(prepared, pose);
  const Image rgba = render_pose(prepared, pose);
  ASSERT_EQ(coverage.size(), std::size_t(width) * height);
  double worst = 0.0, worst_alpha = 0.0;
  int partial = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double exact = pixel_area(region, x, y);
      const float c = coverage[std::size_t(y) * width + x];
      worst = std::max(worst, std::abs(c - exact));
      worst_alpha = std::max(worst_alpha, std::abs(rgba.at(x, y)[3] - exact));
      partial += exact > 0.01 && exact < 0.99;
    }
  }
  EXPECT_GT(partial, 20);  // the boundary really crosses pixels
  EXPECT_LE(worst, 1.0 / 255.0);
  EXPECT_LE(worst_alpha, 1.0 / 255.0);
}

TEST(Antialias, HalfPlaneCoverageIsTheExactAreaForEveryMethodAndMapping) {
  struct Case {
    CoordinateMethod method;
    Mapping mapping;
  };
  for (const Case& c : {Case{CoordinateMethod::mean_value, Mapping::forward},
                        Case{CoordinateMethod::mean_value, Mapping::inverse},
                        Case{CoordinateMethod::harmonic, Mapping::forward},
                        Case{CoordinateMethod::harmonic, Mapping::inverse},
                        Case{CoordinateMethod::green, Mapping::forward}}) {
    SCOPED_TRACE(int(c.method) * 10 + int(c.mapping));
    Scene scene = make_scene(kHalfPlane, Exterior::clear, Filter::ewa);
    scene.coordinates.method = c.method;
    scene.coordinates.mapping = c.mapping;
    expect_exact_coverage(scene, scene.cage, kHalfPlane, 64, 64);
  }
}

// Exterior deform: the whole (rotated) image is drawn, and its rotated rectangle is the
// silhouette.
TEST(Antialias, RotatedImageEdgeIsAntialiasedWithExteriorDeform) {
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  auto rotate = [&](Vec2 p) {
    const Vec2 d = p - Vec2{32, 32};
    return Vec2{32 + 0.8 * (c * d.x - s * d.y), 32 + 0.8 * (s * d.x + c * d.y)};
  };
  const std::vector<Vec2> cage = {{8, 8}, {56, 8}, {56, 56}, {8, 56}};
  Scene scene = make_scene(cage, Exterior::deform, Filter::ewa);
  Pose pose;
  for (Vec2 v : cage) pose.push_back(rotate(v));
  std::vector<Vec2> image_outline;
  for (Vec2 v : std::vector<Vec2>{{0, 0}, {64, 0}, {64, 64}, {0, 64}}) {
    image_outline.push_back(rotate(v));
  }
  // The source's own edge fades over half a texel (bilinear's convention for every filter), so
  // only coverage is exact here; the alpha is checked by the half-plane test.
  const PreparedScene prepared = prepare_scene(scene, opaque_white(64, 64));
  const std::vector<float> coverage = render_coverage(prepared, pose);
  double worst = 0.0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      worst = std::max(
          worst, std::abs(coverage[std::size_t(y) * 64 + x] - pixel_area(image_outline, x, y)));
    }
  }
  EXPECT_LE(worst, 1.0 / 255.0);
}

TEST(Antialias, GreenPartialCageHasASoftSilhouetteAndIsThreadIndependent) {
  Scene scene = make_scene({{10, 10}, {54, 12}, {50, 50}, {12, 46}}, Exterior::clear, Filter::ewa);
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.green.open_edges = {1};
  const PreparedScene prepared = prepare_scene(scene, testing::pattern_image(64, 64));
  Pose pose = scene.cage;
  pose[2] += Vec2{5.3, -3.1};
  pose[1] += Vec2{-2.2, 1.7};
  const std::vector<float> coverage = render_coverage(prepared, pose);
  int partial = 0;
  for (float v : coverage) {
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
    partial += v > 0.02f && v < 0.98f;
  }
  EXPECT_GT(partial, 30);
  Image one, two;
  {
    ThreadLimit limit(1);
    one = render_pose(prepared, pose);
  }
  {
    ThreadLimit limit(2);
    two = render_pose(prepared, pose);
  }
  EXPECT_TRUE(std::ranges::equal(one.pixels(), two.pixels()));
}

// Feather f: alpha = coverage × smoothstep(0, f, d) with d the centre's distance to the edge.
TEST(Antialias, FeatherIsASmoothstepOfTheDistanceToTheBoundary) {
  Scene scene = make_scene(kHalfPlane, Exterior::clear, Filter::ewa);
  scene.sampling.feather = 6.0;
  const PreparedScene prepared = prepare_scene(scene, opaque_white(64, 64));
  const Image rgba = render_pose(prepared, scene.cage);
  const Vec2 a = kHalfPlane[0], d = kHalfPlane[1] - kHalfPlane[0];
  const double length = std::sqrt(d.x * d.x + d.y * d.y);
  double worst = 0.0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double signed_distance = cross(d, Vec2{x + 0.5, y + 0.5} - a) / length;
      const double t = std::clamp(signed_distance / 6.0, 0.0, 1.0);
      const double expected =
          signed_distance > 0 ? pixel_area(kHalfPlane, x, y) * t * t * (3 - 2 * t) : 0.0;
      worst = std::max(worst, std::abs(rgba.at(x, y)[3] - expected));
    }
  }
  EXPECT_LE(worst, 1e-5);
}

TEST(Antialias, FeatherIsReadAndChecked) {
  const std::string head = "morphox: 1\nimage: a.png\ncage: [[0, 0], [10, 0], [0, 10]]\n";
  SceneLoadResult ok = load_scene_string(head + "sampling: {feather: 2.5}\n", "s.yaml", "/");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.scene.sampling.feather, 2.5);
  SceneLoadResult bad = load_scene_string(head + "sampling: {feather: -1}\n", "s.yaml", "/");
  ASSERT_EQ(bad.errors.size(), 1u);
  EXPECT_EQ(
      format_diagnostic(bad.errors[0]).rfind("s.yaml:4:21: error: sampling.feather: must be", 0),
      0u)
      << format_diagnostic(bad.errors[0]);
}

}  // namespace
}  // namespace morphox
