// The pose basis of a timeline's keys: orthonormal directions that span every key and every
// in-between the timeline makes (all but ARAP), and nothing else.

#include "renderer/deform/pose_basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "scene/timeline.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

std::vector<Vec2> polygon(int n) {
  std::vector<Vec2> cage;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    cage.push_back({200 + 80 * std::cos(a), 150 + 60 * std::sin(a)});
  }
  return cage;
}

Pose mapped(const Pose& rest, Vec2 (*f)(Vec2, std::size_t)) {
  Pose pose;
  for (std::size_t i = 0; i < rest.size(); ++i) pose.push_back(f(rest[i], i));
  return pose;
}

const Pose kRest = polygon(12);
const Pose kSquash = mapped(kRest, [](Vec2 v, std::size_t) {
  return Vec2{v.x, 150 + 0.5 * (v.y - 150)};
});
const Pose kBend = mapped(kRest, [](Vec2 v, std::size_t i) {
  return Vec2{v.x + (i % 3 == 0 ? 9.0 : 0.0), v.y + 0.002 * (v.x - 200) * (v.x - 200)};
});
const Pose kMove = mapped(kRest, [](Vec2 v, std::size_t) { return Vec2{v.x + 30, v.y - 12}; });
const Pose kTurn = mapped(kRest, [](Vec2 v, std::size_t) {
  return Vec2{200 + 0.8 * (v.x - 200) - 0.6 * (v.y - 150),
              150 + 0.6 * (v.x - 200) + 0.8 * (v.y - 150)};
});

Pose blend(const Pose& a, const Pose& b, double s) {
  Pose pose;
  for (std::size_t i = 0; i < a.size(); ++i) pose.push_back(a[i] + s * (b[i] - a[i]));
  return pose;
}

// The pose a decomposition stands for.
Pose rebuilt(const PoseBasis& basis, const Pose& rest, const PoseDecomposition& d) {
  Pose pose;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    Vec2 v = d.affine ? (*d.affine)(rest[i]) : rest[i];
    for (std::size_t j = 0; j < basis.dimension(); ++j) {
      v += d.coefficients[j] * Vec2{basis.direction(j)[2 * i], basis.direction(j)[2 * i + 1]};
    }
    pose.push_back(v);
  }
  return pose;
}

double distance(const Pose& a, const Pose& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, length(a[i] - b[i]));
  return worst;
}

TEST(PoseBasis, DirectionsAreOrthonormalAndSpanEveryKey) {
  const std::vector<Pose> keys = {kRest, kSquash, kBend, kSquash, blend(kSquash, kBend, 0.3),
                                  kMove};
  for (bool remove_affine : {true, false}) {
    const PoseBasis basis = pose_basis(kRest, keys, remove_affine);
    // Rest, the repeated squash and the blend add nothing; the squash and the translation are
    // affine.
    EXPECT_EQ(basis.dimension(), remove_affine ? 1u : 3u);
    for (std::size_t a = 0; a < basis.dimension(); ++a) {
      for (std::size_t b = 0; b < basis.dimension(); ++b) {
        double dot = 0.0;
        for (std::size_t k = 0; k < 2 * kRest.size(); ++k) {
          dot += basis.direction(a)[k] * basis.direction(b)[k];
        }
        EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-12) << a << " " << b;
      }
    }
    for (const Pose& key : keys) {
      const std::optional<PoseDecomposition> d = decompose_pose(basis, kRest, key);
      ASSERT_TRUE(d.has_value());
      EXPECT_LT(distance(rebuilt(basis, kRest, *d), key), 1e-9);
    }
  }
}

TEST(PoseBasis, AffinePosesNeedNoDirectionAndTheRestIsExact) {
  const PoseBasis basis = pose_basis(kRest, std::vector<Pose>{kMove, kTurn, kSquash}, true);
  EXPECT_EQ(basis.dimension(), 0u);  // a squash along an axis is affine too
  const std::optional<PoseDecomposition> rest = decompose_pose(basis, kRest, kRest);
  ASSERT_TRUE(rest.has_value());
  EXPECT_FALSE(rest->affine.has_value());  // so the rest comes back bit for bit
  // Green reproduces similarities only: it keeps every displacement.
  EXPECT_EQ(pose_basis(kRest, std::vector<Pose>{kMove, kTurn, kSquash}, false).dimension(), 3u);
}

TEST(PoseBasis, PosesOutsideTheSpanAreRefused) {
  const PoseBasis basis = pose_basis(kRest, std::vector<Pose>{kSquash, kBend}, true);
  Pose other = kRest;
  other[5] += Vec2{4.0, -3.0};
  EXPECT_FALSE(decompose_pose(basis, kRest, other).has_value());
  // A hair outside, but more than the span tolerance: still refused.
  Pose near = kBend;
  near[7].x += 10 * kPoseSpanTolerance;
  EXPECT_FALSE(decompose_pose(basis, kRest, near).has_value());
  near[7].x = kBend[7].x + 0.1 * kPoseSpanTolerance;
  EXPECT_TRUE(decompose_pose(basis, kRest, near).has_value());
}

Scene keyed_scene(Interpolation interpolation) {
  Scene scene = testing::make_scene(kRest);
  scene.timeline.interpolation = interpolation;
  const std::vector<Pose> poses = {kRest, kSquash, kBend, kTurn, kRest};
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Key key;
    key.frame = 1 + 10 * int(k);
    key.pose.base = PoseSpec::Base::vertices;
    key.pose.vertices = poses[k];
    key.tcb = {0.3, -0.4, 0.5};
    scene.timeline.keys.push_back(key);
  }
  scene.timeline.keys[1].ease.bezier = {0.3, -0.6, 0.7, 1.6};  // overshoots
  return scene;
}

TEST(PoseBasis, EveryInBetweenOfTheTimelineIsInTheSpan) {
  for (Interpolation interpolation : {Interpolation::step, Interpolation::linear,
                                      Interpolation::catmull_rom, Interpolation::tcb}) {
    const Scene scene = keyed_scene(interpolation);
    const TimelineEvaluator timeline(scene);
    ASSERT_TRUE(timeline.poses_are_key_combinations());
    const std::optional<PoseBasis> basis =
        table_pose_basis(CoordinateMethod::mean_value, kRest, timeline.key_poses());
    ASSERT_TRUE(basis.has_value());
    EXPECT_EQ(basis->dimension(), 1u);  // the bend; the squash and the turn are affine
    for (double frame = -3.0; frame <= 45.0; frame += 0.37) {
      const Pose pose = timeline.pose_at(frame);
      const std::optional<PoseDecomposition> d = decompose_pose(*basis, kRest, pose);
      ASSERT_TRUE(d.has_value()) << frame;
      EXPECT_LT(distance(rebuilt(*basis, kRest, *d), pose), 1e-9) << frame;
    }
  }
}

TEST(PoseBasis, TheTableUsesItOnlyWhenSmaller) {
  const TimelineEvaluator arap(keyed_scene(Interpolation::arap));
  EXPECT_FALSE(arap.poses_are_key_combinations());
  const TimelineEvaluator linear(keyed_scene(Interpolation::linear));
  // Green keeps squash, bend and turn: 2 · 3 values per point against 2 · 12.
  const std::optional<PoseBasis> green = table_pose_basis(CoordinateMethod::green, kRest, linear.key_poses());
  ASSERT_TRUE(green.has_value());
  EXPECT_EQ(green->dimension(), 3u);
  // A pentagon with three independent bent keys: 2 · 3 values exceed its 5 coordinates.
  const Pose pentagon = polygon(5);
  Scene scene = testing::make_scene(pentagon);
  const Vec2 pushes[3] = {{5.0, 2.0}, {-3.0, 4.0}, {1.0, -6.0}};
  for (int k = 0; k < 3; ++k) {
    Key key;
    key.frame = 2 + k;
    key.pose.base = PoseSpec::Base::vertices;
    key.pose.vertices = pentagon;
    key.pose.vertices[std::size_t(k)] += pushes[k];
    scene.timeline.keys.push_back(key);
  }
  EXPECT_FALSE(table_pose_basis(CoordinateMethod::mean_value, pentagon, TimelineEvaluator(scene).key_poses())
                   .has_value());
  scene.timeline.keys.resize(2);
  EXPECT_TRUE(table_pose_basis(CoordinateMethod::mean_value, pentagon, TimelineEvaluator(scene).key_poses())
                  .has_value());
}

}  // namespace
}  // namespace morphox
