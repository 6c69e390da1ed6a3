#include "renderer/render/frame_renderer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/cancel.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/raster/sampling.h"
#include "renderer/render/frame_passes.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::arrow_cage;
using testing::make_scene;
using testing::max_abs_difference;
using testing::pattern_image;

// A non-convex 8-vertex cage inside a 64 × 48 image.
struct Affine2 {
  double a, b, c, d, e, f;  // (a x + b y + c, d x + e y + f)
  Vec2 operator()(Vec2 p) const { return {a * p.x + b * p.y + c, d * p.x + e * p.y + f}; }
  Affine2 inverse() const {
    const double det = a * e - b * d;
    const double ia = e / det, ib = -b / det, id = -d / det, ie = a / det;
    return {ia, ib, -(ia * c + ib * f), id, ie, -(id * c + ie * f)};
  }
};

Pose transformed(const std::vector<Vec2>& cage, const Affine2& m) {
  Pose pose;
  for (Vec2 v : cage) pose.push_back(m(v));
  return pose;
}

const Affine2 kRotateScaleShift{1.1 * std::cos(0.35), -1.1 * std::sin(0.35), 9.0,
                                1.1 * std::sin(0.35), 1.1 * std::cos(0.35),  -6.0};

TEST(FrameRenderer, IdentityPoseNearestReproducesTheSourceExactly) {
  for (Exterior exterior : {Exterior::deform, Exterior::clear}) {
    const Scene scene = make_scene(arrow_cage(), exterior, Filter::nearest);
    const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
    const Image out = render_pose(prepared, scene.cage);
    // Pixels the cage boundary crosses are antialiased (antialias_test.cpp); compare the rest.
    const std::vector<float> coverage = render_coverage(prepared, scene.cage);
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x) {
        const bool drawn = coverage[std::size_t(y) * 64 + x] == 1.0f;
        for (int c = 0; c < 4; ++c) {
          if (drawn) {
            ASSERT_EQ(out.at(x, y)[c], prepared.source.at(x, y)[c]) << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(FrameRenderer, IdentityPoseBilinearIsWithin1e6AtPixelCentres) {
  const Scene scene = make_scene(arrow_cage(), Exterior::deform, Filter::bilinear);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  const Image out = render_pose(prepared, scene.cage);
  EXPECT_LE(max_abs_difference(out, prepared.source), 1e-6);
}

TEST(FrameRenderer, AffinePoseEqualsAnAffineWarpOfTheSource) {
  const Scene scene = make_scene(arrow_cage(), Exterior::deform, Filter::bilinear);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  const Image out = render_pose(prepared, transformed(scene.cage, kRotateScaleShift));
  const Affine2 source_from_canvas = kRotateScaleShift.inverse();
  int compared = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 src = source_from_canvas({x + 0.5, y + 0.5});
      // Stay a pixel away from the meshed rectangle's border, where coverage ends.
      if (src.x < 1 || src.y < 1 || src.x > 63 || src.y > 47) continue;
      float expected[4];
      sample_bilinear(prepared.source, src, expected);
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(out.at(x, y)[c], expected[c], 1e-5) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
}

TEST(FrameRenderer, InjectivePoseWritesEveryCoveredPixelExactlyOnce) {
  const Scene scene = make_scene(arrow_cage(), Exterior::clear, Filter::bilinear);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose pose = scene.cage;
  pose[2] = {61, 5};  // non-affine, still injective
  pose[5] = {30, 30};
  const std::vector<std::int32_t> counts = coverage_counts(prepared, pose);
  int inside = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      const int count = counts[y * 64 + x];
      ASSERT_LE(count, 1) << x << "," << y;
      // Pixel centres exactly on the deformed cage's boundary may go either way.
      bool near_boundary = false;
      for (std::size_t i = 0; i < pose.size(); ++i) {
        const Vec2 a = pose[i], b = pose[(i + 1) % pose.size()];
        const double d = std::abs(cross(b - a, p - a)) / length(b - a);
        if (d < 0.01) near_boundary = true;
      }
      if (near_boundary) continue;
      if (point_in_polygon(pose, p)) {
        ASSERT_EQ(count, 1) << x << "," << y;
        ++inside;
      } else {
        ASSERT_EQ(count, 0) << x << "," << y;
      }
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST(FrameRenderer, OneAndTwoThreadsGiveIdenticalBytesEvenWithFolds) {
  const Scene scene = make_scene(arrow_cage(), Exterior::deform, Filter::bilinear);
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  Pose folded = scene.cage;
  folded[3] = {8, 30};  // drags a vertex across the cage: triangles flip and overlap
  for (const Pose& pose : {Pose(scene.cage), folded}) {
    Image one, two;
    {
      ThreadLimit limit(1);
      one = render_pose(prepared, pose);
    }
    {
      ThreadLimit limit(2);
      two = render_pose(prepared, pose);
    }
    ASSERT_EQ(one.pixels().size(), two.pixels().size());
    EXPECT_EQ(
        std::memcmp(one.pixels().data(), two.pixels().data(), one.pixels().size() * sizeof(float)),
        0);
  }
}

// A large cage: a 192-vertex zig-zag ring half-way to its circle, with the default filter and
// map refinement for the pose. Prepared (mesh, coordinates) and rendered with one and with two
// threads: the same mesh and the same bytes.
TEST(FrameRenderer, OneAndTwoThreadsGiveIdenticalBytesOnALargeCage) {
  const int n = 192, size = 240;
  std::vector<Vec2> ring;
  Pose half_way;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n, r = 0.4 * size;
    const Vec2 dir{std::cos(a), std::sin(a)}, centre{size / 2.0, size / 2.0};
    ring.push_back(centre + r * (i % 2 == 0 ? 1.05 : 0.95) * dir);
    half_way.push_back(centre + r * (i % 2 == 0 ? 1.025 : 0.975) * dir);
  }
  Scene scene = make_scene(ring, Exterior::clear, Scene{}.sampling.filter);
  Key rest, moved;
  rest.frame = 1;
  moved.frame = 2;
  moved.pose.base = PoseSpec::Base::vertices;
  moved.pose.vertices = half_way;
  scene.timeline.keys = {rest, moved};
  const Image source = pattern_image(size, size);
  std::vector<Image> frames;
  std::vector<std::size_t> vertices;
  for (const int threads : {1, 2}) {
    ThreadLimit limit(threads);
    const PreparedScene prepared = prepare_scene(scene, source);
    vertices.push_back(prepared.mesh.vertices.size());
    frames.push_back(render_pose(prepared, half_way));
  }
  EXPECT_GT(vertices[0], std::size_t(5 * n));
  EXPECT_EQ(vertices[0], vertices[1]);
  ASSERT_EQ(frames[0].pixels().size(), frames[1].pixels().size());
  EXPECT_EQ(std::memcmp(frames[0].pixels().data(), frames[1].pixels().data(),
                        frames[0].pixels().size() * sizeof(float)),
            0);
}

TEST(FrameRenderer, InverseMappingAgreesWithForwardForAffinePoses) {
  Scene forward = make_scene(arrow_cage(), Exterior::clear, Filter::bilinear);
  Scene inverse = forward;
  inverse.coordinates.mapping = Mapping::inverse;
  const Image source = pattern_image(64, 48);
  const PreparedScene pf = prepare_scene(forward, source);
  const PreparedScene pi = prepare_scene(inverse, source);
  const Pose pose = transformed(forward.cage, kRotateScaleShift);
  const Image a = render_pose(pf, pose);
  const Image b = render_pose(pi, pose);
  int compared = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      if (!point_in_polygon(pose, p)) continue;
      bool near_boundary = false;
      for (std::size_t i = 0; i < pose.size(); ++i) {
        const Vec2 u = pose[i], v = pose[(i + 1) % pose.size()];
        if (std::abs(cross(v - u, p - u)) / length(v - u) < 0.01) near_boundary = true;
      }
      if (near_boundary) continue;
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(a.at(x, y)[c], b.at(x, y)[c], 1e-5) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

// A frame polls its cancellation flag per band of rows, in every renderer: forward (with and
// without data passes), inverse mean value and inverse harmonic (whose pose mesh and solve
// poll it too). Set, the frame throws Cancelled; unset, it is the frame rendered without one.
TEST(FrameRenderer, ACancelFlagStopsTheFrameInEveryRenderer) {
  const Image source = pattern_image(64, 48);
  std::atomic<bool> cancel{false};
  for (const auto& [mapping, method] : {std::pair{Mapping::forward, CoordinateMethod::mean_value},
                                        std::pair{Mapping::inverse, CoordinateMethod::mean_value},
                                        std::pair{Mapping::inverse, CoordinateMethod::harmonic}}) {
    SCOPED_TRACE(int(mapping) * 10 + int(method));
    Scene scene = make_scene(arrow_cage(), Exterior::clear, Filter::bilinear);
    scene.coordinates.mapping = mapping;
    scene.coordinates.method = method;
    const PreparedScene prepared = prepare_scene(scene, source);
    const Pose pose = transformed(scene.cage, kRotateScaleShift);
    cancel = false;
    EXPECT_EQ(
        max_abs_difference(render_pose(prepared, pose, {}, &cancel), render_pose(prepared, pose)),
        0.0);
    cancel = true;
    EXPECT_THROW(render_pose(prepared, pose, {}, &cancel), Cancelled);
    EXPECT_THROW(render_frame(prepared, 1.0, &cancel), Cancelled);
    if (mapping == Mapping::forward) {
      EXPECT_THROW(render_frame_with_passes(prepared, 1.0, {Pass::rgba, Pass::st}, &cancel),
                   Cancelled);
    }
  }
}

TEST(FrameRenderer, CanvasOffsetAndBackgroundAreApplied) {
  Scene scene = make_scene(arrow_cage(), Exterior::clear, Filter::nearest);
  scene.canvas.size = std::array<int, 2>{80, 60};
  scene.canvas.offset = {10, 5};
  scene.canvas.background = {0.0f, 0.0f, 0.25f, 1.0f};
  const PreparedScene prepared = prepare_scene(scene, pattern_image(64, 48));
  const Image out = render_pose(prepared, scene.cage);
  ASSERT_EQ(out.width(), 80);
  ASSERT_EQ(out.height(), 60);
  EXPECT_EQ(out.at(0, 0)[2], 0.25f);
  EXPECT_EQ(out.at(0, 0)[3], 1.0f);
  // Source pixel (30, 20) lies inside the cage and lands at canvas (40, 25), over the background.
  const float* src = prepared.source.at(30, 20);
  const float* dst = out.at(40, 25);
  EXPECT_FLOAT_EQ(dst[0], src[0]);
  EXPECT_FLOAT_EQ(dst[2], src[2] + (1 - src[3]) * 0.25f);
  EXPECT_FLOAT_EQ(dst[3], src[3] + (1 - src[3]) * 1.0f);
}

}  // namespace
}  // namespace morphox
