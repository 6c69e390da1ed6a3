// Interpolation modes of the timeline (catmull-rom, tcb, arap next to step and linear), easing
// on splines, and the pose building blocks (regular, from: key, groups) loaded from YAML.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene/easing.h"
#include "scene/scene_io.h"
#include "scene/timeline.h"
#include "tests/scene/test_shapes.h"

namespace morphox {
namespace {

using testing::star;

Pose rotated(const Pose& p, Vec2 pivot, double radians) {
  Pose out;
  for (const Vec2& v : p) {
    const Vec2 d = v - pivot;
    out.push_back(pivot + Vec2{std::cos(radians) * d.x - std::sin(radians) * d.y,
                               std::sin(radians) * d.x + std::cos(radians) * d.y});
  }
  return out;
}

Key explicit_key(int frame, Pose vertices) {
  Key key;
  key.frame = frame;
  key.pose.base = PoseSpec::Base::vertices;
  key.pose.vertices = std::move(vertices);
  return key;
}

// Four unevenly spaced keys: rest, turned and moved, squashed, bent.
Scene four_key_scene(Interpolation mode) {
  Scene scene;
  scene.cage = star(5, {100, 100}, 60, 25);
  Pose a = rotated(scene.cage, {100, 100}, 0.7);
  for (Vec2& v : a) v += Vec2{15, -5};
  Pose b = scene.cage;
  for (Vec2& v : b) v = {v.x * 1.3 - 30, 0.8 * v.y + 20};
  Pose c = scene.cage;
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] += Vec2{5.0 * std::sin(double(i)), 3.0 * double(i % 3)};
  scene.timeline.keys = {explicit_key(1, scene.cage), explicit_key(4, a), explicit_key(12, b),
                         explicit_key(15, c)};
  scene.timeline.interpolation = mode;
  return scene;
}

double max_distance(const Pose& a, const Pose& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, length(a[i] - b[i]));
  return d;
}

class TimelineModes : public ::testing::TestWithParam<Interpolation> {};

TEST_P(TimelineModes, KeysAreReproducedExactlyAndApproachedContinuously) {
  const Scene scene = four_key_scene(GetParam());
  const TimelineEvaluator timeline(scene);
  const auto& keys = timeline.key_poses();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double f = scene.timeline.keys[k].frame;
    EXPECT_EQ(timeline.pose_at(f), keys[k]) << "key " << k;
    EXPECT_EQ(pose_at(scene, keys, f), keys[k]) << "key " << k;
    // Leaving a key (every mode) and arriving at one (all but step) is continuous.
    if (k + 1 < keys.size()) {
      EXPECT_LT(max_distance(timeline.pose_at(f + 1e-7), keys[k]), 1e-4);
    }
    if (k > 0 && GetParam() != Interpolation::step) {
      EXPECT_LT(max_distance(timeline.pose_at(f - 1e-7), keys[k]), 1e-4);
    }
  }
}

TEST_P(TimelineModes, APureFunctionOfTheFrame) {
  const Scene scene = four_key_scene(GetParam());
  const TimelineEvaluator timeline(scene);
  const Pose later = timeline.pose_at(13.25);
  timeline.pose_at(2.5);
  EXPECT_EQ(timeline.pose_at(13.25), later);
  EXPECT_EQ(TimelineEvaluator(scene).pose_at(13.25), later);
  EXPECT_EQ(pose_at(scene, timeline.key_poses(), 13.25), later);
}

INSTANTIATE_TEST_SUITE_P(EveryMode, TimelineModes,
                         ::testing::Values(Interpolation::step, Interpolation::linear,
                                           Interpolation::catmull_rom, Interpolation::tcb,
                                           Interpolation::arap));

// One-sided finite-difference velocity of the pose at `frame`.
Pose velocity(const TimelineEvaluator& t, double frame, double h) {
  const Pose a = t.pose_at(frame), b = t.pose_at(frame + h);
  Pose v;
  for (std::size_t i = 0; i < a.size(); ++i) v.push_back((1.0 / h) * (b[i] - a[i]));
  return v;
}

TEST(TimelineCatmullRom, IsC1AcrossUnevenlySpacedKeys) {
  const Scene scene = four_key_scene(Interpolation::catmull_rom);
  const TimelineEvaluator timeline(scene);
  const double h = 1e-6;
  for (int frame : {4, 12}) {
    const Pose left = velocity(timeline, frame, -h), right = velocity(timeline, frame, h);
    EXPECT_LT(max_distance(left, right), 1e-3) << "frame " << frame;
  }
  // Linear is not: the velocity jumps at the keys.
  const TimelineEvaluator linear(four_key_scene(Interpolation::linear));
  EXPECT_GT(max_distance(velocity(linear, 4, -h), velocity(linear, 4, h)), 1.0);
}

TEST(TimelineTcb, ZeroParametersEqualCatmullRom) {
  const TimelineEvaluator tcb(four_key_scene(Interpolation::tcb));
  const TimelineEvaluator cr(four_key_scene(Interpolation::catmull_rom));
  for (double f = 1.0; f <= 15.0; f += 0.25) EXPECT_EQ(tcb.pose_at(f), cr.pose_at(f)) << f;
}

TEST(TimelineTcb, ContinuityMakesACornerAndTensionFlattens) {
  Scene scene = four_key_scene(Interpolation::tcb);
  scene.timeline.keys[1].tcb.continuity = 0.8;
  const TimelineEvaluator corner(scene);
  const double h = 1e-6;
  EXPECT_GT(max_distance(velocity(corner, 4, -h), velocity(corner, 4, h)), 1.0);
  scene.timeline.keys[1].tcb = {1.0, 0.0, 0.0};
  const TimelineEvaluator tense(scene);
  EXPECT_LT(max_distance(velocity(tense, 4, h), Pose(scene.cage.size())), 1e-3);
  EXPECT_LT(max_distance(velocity(tense, 4, -h), Pose(scene.cage.size())), 1e-3);
}

TEST(TimelineEasing, AppliesToSplineLocalTime) {
  Scene scene = four_key_scene(Interpolation::catmull_rom);
  const TimelineEvaluator plain(scene);
  scene.timeline.keys[1].ease = *easing_from_keyword("ease-in-out");
  const TimelineEvaluator eased(scene);
  const double s = apply_easing(scene.timeline.keys[1].ease, 0.25);
  EXPECT_EQ(eased.pose_at(4 + 0.25 * 8), plain.pose_at(4 + s * 8));
  // Zero end slopes: the motion stops at the segment's start.
  EXPECT_LT(max_distance(velocity(eased, 4, 1e-6), Pose(scene.cage.size())), 1e-2);
}

std::vector<double> edge_lengths(const Pose& p) {
  std::vector<double> out;
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back(length(p[(i + 1) % p.size()] - p[i]));
  return out;
}

Scene rotation_scene(Interpolation mode, double degrees) {
  Scene scene;
  scene.cage = star(6, {0, 0}, 100, 40);
  scene.timeline.keys = {
      explicit_key(0, scene.cage),
      explicit_key(10, rotated(scene.cage, {0, 0}, degrees * std::numbers::pi / 180))};
  scene.timeline.interpolation = mode;
  return scene;
}

TEST(TimelineArap, RotationBy170KeepsEdgeLengthsAndLinearDoesNot) {
  const TimelineEvaluator arap(rotation_scene(Interpolation::arap, 170));
  const TimelineEvaluator linear(rotation_scene(Interpolation::linear, 170));
  const std::vector<double> rest = edge_lengths(arap.key_poses()[0]);
  for (double f = 0.5; f < 10.0; f += 0.5) {
    const std::vector<double> e = edge_lengths(arap.pose_at(f));
    for (std::size_t i = 0; i < e.size(); ++i) EXPECT_NEAR(e[i] / rest[i], 1.0, 1e-9) << f;
  }
  // Half way the rigid in-between is the rest cage turned by 85°.
  EXPECT_LT(max_distance(arap.pose_at(5),
                         rotated(arap.key_poses()[0], {0, 0}, 85 * std::numbers::pi / 180)),
            1e-9 * 100);
  // Linear shrinks every edge by cos(85°) at mid-segment.
  const std::vector<double> mid = edge_lengths(linear.pose_at(5));
  for (std::size_t i = 0; i < mid.size(); ++i) {
    EXPECT_NEAR(mid[i] / rest[i], std::cos(85 * std::numbers::pi / 180), 1e-9);
  }
}

TEST(TimelineArap, FullSpinInThreeKeyedThirdsStaysRigid) {
  Scene scene = rotation_scene(Interpolation::arap, 0);
  scene.timeline.keys.clear();
  for (int k = 0; k <= 3; ++k) {
    scene.timeline.keys.push_back(
        explicit_key(12 * k, rotated(scene.cage, {0, 0}, k * 2 * std::numbers::pi / 3)));
  }
  const TimelineEvaluator arap(scene);
  const std::vector<double> rest = edge_lengths(scene.cage);
  for (double f = 0.0; f <= 36.0; f += 0.75) {
    const std::vector<double> e = edge_lengths(arap.pose_at(f));
    for (std::size_t i = 0; i < e.size(); ++i) ASSERT_NEAR(e[i] / rest[i], 1.0, 1e-9) << f;
    // Evenly keyed thirds: the angle grows at a constant rate (natural ends, Catmull–Rom).
    EXPECT_LT(
        max_distance(arap.pose_at(f), rotated(scene.cage, {0, 0}, f / 36 * 2 * std::numbers::pi)),
        1e-7);
  }
}

TEST(TimelineArap, AffineKeysGiveAffineInBetweens) {
  Scene scene;
  scene.cage = star(5, {50, 40}, 50, 20);
  auto affine = [&](double a, double b, double c, double d, Vec2 t) {
    Pose p;
    for (const Vec2& v : scene.cage) p.push_back(Vec2{a * v.x + b * v.y, c * v.x + d * v.y} + t);
    return p;
  };
  scene.timeline.keys = {explicit_key(0, scene.cage),
                         explicit_key(5, affine(1.2, 0.4, -0.3, 0.9, {10, 5})),
                         explicit_key(14, affine(0.2, -1.1, 1.0, 0.5, {-20, 30}))};
  scene.timeline.interpolation = Interpolation::arap;
  const TimelineEvaluator arap(scene);
  for (double f = 0.3; f < 14.0; f += 0.7) {
    const Pose p = arap.pose_at(f);
    // The affine map through vertices 0, 1, 2 must carry every other vertex too.
    const Vec2 r1 = scene.cage[1] - scene.cage[0], r2 = scene.cage[2] - scene.cage[0];
    const Vec2 p1 = p[1] - p[0], p2 = p[2] - p[0];
    const double det = cross(r1, r2);
    for (std::size_t i = 3; i < p.size(); ++i) {
      const Vec2 r = scene.cage[i] - scene.cage[0];
      const double u = cross(r, r2) / det, w = cross(r1, r) / det;
      const Vec2 expected = p[0] + u * p1 + w * p2;
      EXPECT_NEAR(p[i].x, expected.x, 1e-9 * 100) << f;
      EXPECT_NEAR(p[i].y, expected.y, 1e-9 * 100) << f;
    }
  }
}

// ---- pose building blocks, end to end from YAML ----

TEST(TimelineBuildingBlocks, RegularFromKeyAndGroups) {
  auto loaded = load_scene_string(R"(morphox: 1
image: a.png
cage: [[0, 0], [10, 0], [10, 10], [0, 10]]
groups: {right: [1, 2]}
timeline:
  keys:
    - {frame: 1, pose: rest}
    - {frame: 2, pose: {translate: {by: [5, 0], group: right}}}
    - {frame: 3, pose: {regular: {center: [5, 5], radius: 2}}}
    - {frame: 4, pose: {from: key 2, rotate: {degrees: 90, pivot: [10, 5], group: right},
                        move: {group: right, 1: [0, 1]}}}
)");
  ASSERT_TRUE(loaded.ok()) << format_diagnostic(loaded.errors[0]);
  const std::vector<Pose> poses = resolve_key_poses(loaded.scene);
  EXPECT_EQ(poses[1], (Pose{{0, 0}, {15, 0}, {15, 10}, {0, 10}}));
  // Clockwise on screen like the cage, vertex 0 at 0° (to the right of the centre).
  EXPECT_NEAR(poses[2][0].x, 7, 1e-12);
  EXPECT_NEAR(poses[2][0].y, 5, 1e-12);
  EXPECT_NEAR(poses[2][1].x, 5, 1e-12);
  EXPECT_NEAR(poses[2][1].y, 7, 1e-12);
  // From key 2 (the translated one): only the group turns about (10, 5), then vertex 1 moves.
  EXPECT_EQ(poses[3][0], (Vec2{0, 0}));
  EXPECT_EQ(poses[3][3], (Vec2{0, 10}));
  EXPECT_NEAR(poses[3][1].x, 5, 1e-12);   // (15, 0) turned 90° counter-clockwise on screen
  EXPECT_NEAR(poses[3][1].y, 1, 1e-12);   // about (10, 5) → (5, 0), then +1 in y
  EXPECT_NEAR(poses[3][2].x, 15, 1e-12);  // (15, 10) → (15, 0)
  EXPECT_NEAR(poses[3][2].y, 0, 1e-12);
}

TEST(TimelineBuildingBlocks, EveryModeAndEaseIsAccepted) {
  for (const char* mode : {"step", "linear", "catmull-rom", "tcb", "arap"}) {
    const std::string text = std::string(R"(morphox: 1
image: a.png
cage: [[0, 0], [10, 0], [10, 10], [0, 10]]
timeline:
  interpolation: )") + mode + R"(
  keys:
    - {frame: 1, pose: rest, ease: ease-in, tension: 0.5, continuity: -0.2, bias: 1}
    - {frame: 5, pose: {rotate: {degrees: 120}}, interpolation: arap, ease: [0.2, 0, 0.3, 1.4]}
    - {frame: 9, pose: previous}
output: {path: out.png, motion_blur: {shutter: 0.5, samples: 8}}
)";
    auto loaded = load_scene_string(text);
    ASSERT_TRUE(loaded.ok()) << mode << ": " << format_diagnostic(loaded.errors[0]);
    EXPECT_EQ(loaded.scene.output.motion_blur.samples, 8);
    EXPECT_EQ(loaded.scene.output.motion_blur.shutter, 0.5);
  }
}

TEST(TimelineBuildingBlocks, MotionBlurFieldsAreChecked) {
  const std::string head = "morphox: 1\nimage: a.png\ncage: [[0, 0], [10, 0], [10, 10]]\n";
  auto bad = load_scene_string(
      head + "output: {path: o.png, motion_blur: {shutter: 1.5, samples: 0}}\n", "s.yaml");
  ASSERT_EQ(bad.errors.size(), 2u);
  EXPECT_EQ(format_diagnostic(bad.errors[0]).substr(0, 75),
            "s.yaml:4:46: error: output.motion_blur.shutter: must lie in [0, 1] (a fract");
  EXPECT_NE(bad.errors[1].message.find("samples: must be from 1 to 256"), std::string::npos);
  auto unknown = load_scene_string(head + "output: {path: o.png, motion_blur: {angle: 180}}\n");
  ASSERT_EQ(unknown.errors.size(), 1u);
  EXPECT_NE(unknown.errors[0].message.find("unknown key 'angle'"), std::string::npos);
  auto defaults = load_scene_string(head + "output: {path: o.png, motion_blur: {samples: 4}}\n");
  ASSERT_TRUE(defaults.ok());
  EXPECT_EQ(defaults.scene.output.motion_blur.shutter, 0.5);
  EXPECT_TRUE(defaults.scene.output.motion_blur.enabled());
  EXPECT_FALSE(MotionBlurSettings{}.enabled());
}

}  // namespace
}  // namespace morphox
