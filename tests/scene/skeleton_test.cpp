// Forward kinematics and two-bone IK (scene/skeleton.h, docs/math.md §5.4): rest is the
// identity, a bone turns about its head counter-clockwise on screen, children ride on their
// parents, angles interpolate as keyed, IK reaches the target on the named side.

#include "scene/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace morphox {
namespace {

Skeleton arm() {
  Skeleton s;
  s.bones = {{"upper", "", {100, 100}, {200, 100}, {}},
             {"fore", "upper", {200, 100}, {280, 100}, {}},
             {"hand", "fore", {290, 105}, {300, 105}, {}}};  // a head off its parent's tail
  return s;
}

double distance(Vec2 a, Vec2 b) {
  return length(a - b);
}

TEST(Skeleton, RestIsTheIdentity) {
  Skeleton s = arm();
  s.keys = {SkeletonKey{1, {}, {}, {}, {}, {}, {}}};
  const SkeletonEvaluator e(s, Interpolation::linear);
  for (const BoneMatrix& m : e.world_at(1.0)) {
    const Vec2 p{12.5, -7.0};
    EXPECT_EQ(m(p).x, p.x);
    EXPECT_EQ(m(p).y, p.y);
  }
}

TEST(Skeleton, RotateIsCounterClockwiseOnScreenAboutTheHead) {
  const Bone bone{"b", "", {10, 20}, {30, 20}, {}};
  const BoneMatrix m = bone_local_matrix(bone, {90.0, {0, 0}, {1, 1}});
  // On screen (y down) counter-clockwise turns +x toward −y.
  EXPECT_NEAR(m(bone.tail).x, 10.0, 1e-12);
  EXPECT_NEAR(m(bone.tail).y, 0.0, 1e-12);
  EXPECT_NEAR(m(bone.head).x, 10.0, 1e-12);
  EXPECT_NEAR(m(bone.head).y, 20.0, 1e-12);
}

TEST(Skeleton, ScaleIsAlongAndAcrossTheBone) {
  const Bone bone{"b", "", {0, 0}, {10, 10}, {}};  // along the diagonal
  const BoneMatrix m = bone_local_matrix(bone, {0.0, {3, 4}, {2.0, 0.5}});
  EXPECT_NEAR(m({10, 10}).x, 23.0, 1e-12);  // twice as long, then translated
  EXPECT_NEAR(m({10, 10}).y, 24.0, 1e-12);
  EXPECT_NEAR(m({1, -1}).x, 3.5, 1e-12);  // half as wide
  EXPECT_NEAR(m({1, -1}).y, 3.5, 1e-12);
}

// A child's head at every frame is its parent's world map of the child's rest head (the child
// not translated), whatever the keys.
TEST(Skeleton, ChildrenRideOnTheirParents) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-180.0, 180.0), shift(-50.0, 50.0), factor(0.5, 2.0);
  Skeleton s = arm();
  for (int frame : {1, 10, 25}) {
    SkeletonKey key;
    key.frame = frame;
    for (const Bone& b : s.bones) {
      key.bones[b.name] = {angle(random),
                           b.name == "upper" ? Vec2{shift(random), shift(random)} : Vec2{0, 0},
                           {factor(random), factor(random)}};
    }
    s.keys.push_back(key);
  }
  for (Interpolation interpolation :
       {Interpolation::linear, Interpolation::catmull_rom, Interpolation::step}) {
    const SkeletonEvaluator e(s, interpolation);
    for (double t = 0.0; t <= 26.0; t += 0.37) {
      const std::vector<BoneMatrix> w = e.world_at(t);
      for (std::size_t b = 1; b < s.bones.size(); ++b) {
        const Vec2 head = w[b](s.bones[b].head);
        const Vec2 carried = w[b - 1](s.bones[b].head);
        EXPECT_NEAR(head.x, carried.x, 1e-9) << t;
        EXPECT_NEAR(head.y, carried.y, 1e-9) << t;
      }
    }
  }
}

// 0 → 170 turns 170° and keeps the bone's length exactly on the way; 170 → −170 turns 340°
// back (no shortest path).
TEST(Skeleton, AnglesInterpolateAsKeyed) {
  Skeleton s = arm();
  SkeletonKey a, b, c;
  a.frame = 1;
  b.frame = 11;
  b.bones["upper"] = {170.0, {0, 0}, {1, 1}};
  c.frame = 21;
  c.bones["upper"] = {-170.0, {0, 0}, {1, 1}};
  s.keys = {a, b, c};
  const SkeletonEvaluator e(s, Interpolation::linear);
  EXPECT_DOUBLE_EQ(e.transforms_at(6.0)[0].rotate, 85.0);
  EXPECT_DOUBLE_EQ(e.transforms_at(16.0)[0].rotate, 0.0);
  for (double t = 1.0; t <= 21.0; t += 0.25) {
    const BoneMatrix m = e.world_at(t)[0];
    EXPECT_NEAR(distance(m(s.bones[0].head), m(s.bones[0].tail)), 100.0, 1e-9);
    const double expected = t <= 11.0 ? 17.0 * (t - 1.0) : 170.0 - 34.0 * (t - 11.0);
    EXPECT_NEAR(e.transforms_at(t)[0].rotate, expected, 1e-9);
  }
}

TEST(Skeleton, BonesNotNamedInAKeyAreAtRest) {
  Skeleton s = arm();
  SkeletonKey a, b;
  a.frame = 1;
  a.bones["fore"] = {40.0, {0, 0}, {1, 1}};
  b.frame = 5;
  b.bones["upper"] = {20.0, {0, 0}, {1, 1}};
  s.keys = {a, b};
  const SkeletonEvaluator e(s, Interpolation::linear);
  EXPECT_DOUBLE_EQ(e.transforms_at(3.0)[1].rotate, 20.0);  // 40 → 0
  EXPECT_DOUBLE_EQ(e.transforms_at(3.0)[0].rotate, 10.0);  // 0 → 20
  EXPECT_DOUBLE_EQ(e.transforms_at(0.0)[1].rotate, 40.0);  // held before the first key
  EXPECT_DOUBLE_EQ(e.transforms_at(9.0)[0].rotate, 20.0);  // and after the last
}

TEST(Skeleton, HierarchyRefusesCyclesAndUnknownParents) {
  Skeleton s = arm();
  s.bones[0].parent = "hand";
  EXPECT_THROW(bone_hierarchy(s), std::invalid_argument);
  s.bones[0].parent = "nobody";
  EXPECT_THROW(bone_hierarchy(s), std::invalid_argument);
}

// Reachable targets are reached to 1e-9 px on the named side; unreachable ones leave the
// chain collinear, pointing at the target.
TEST(Skeleton, TwoBoneIkReachesTheTargetOnTheNamedSide) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-300.0, 300.0);
  int reachable = 0, unreachable = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec2 root{0, 0}, joint{coordinate(random) / 3, coordinate(random) / 3};
    const Vec2 tip = joint + Vec2{coordinate(random) / 3, coordinate(random) / 3};
    const Vec2 target{coordinate(random), coordinate(random)};
    const double l1 = length(joint - root), l2 = length(tip - joint), d = length(target - root);
    for (bool clockwise : {true, false}) {
      const TwoBoneSolution ik = two_bone_ik(root, joint, tip, target, clockwise);
      auto rotate = [](Vec2 p, Vec2 c, double a) {
        const Vec2 q = p - c;
        return c +
               Vec2{std::cos(a) * q.x - std::sin(a) * q.y, std::sin(a) * q.x + std::cos(a) * q.y};
      };
      const Vec2 j = rotate(joint, root, ik.upper);
      const Vec2 t = rotate(rotate(tip, root, ik.upper), j, ik.lower);
      EXPECT_NEAR(length(j - root), l1, 1e-9);
      EXPECT_NEAR(length(t - j), l2, 1e-9);
      if (d > std::abs(l1 - l2) + 1e-6 && d < l1 + l2 - 1e-6) {
        ++reachable;
        EXPECT_NEAR(t.x, target.x, 1e-9);
        EXPECT_NEAR(t.y, target.y, 1e-9);
        // Clockwise on screen (y down) is a positive cross product.
        const double turn = cross(j - root, t - j);
        EXPECT_TRUE(clockwise ? turn > 0.0 : turn < 0.0) << trial;
      } else if (d > l1 + l2 + 1e-6 || d < std::abs(l1 - l2) - 1e-6) {
        ++unreachable;
        // Collinear, and the tip on the ray from the root through the target.
        EXPECT_NEAR(cross(j - root, t - j), 0.0, 1e-6 * l1 * l2);
        EXPECT_NEAR(cross(t - root, target - root), 0.0, 1e-6 * length(t) * d);
        EXPECT_GT(dot(t - root, target - root), 0.0);
      }
    }
  }
  EXPECT_GT(reachable, 50);
  EXPECT_GT(unreachable, 50);
}

TEST(Skeleton, IkMixBlendsFromForwardKinematics) {
  Skeleton s = arm();
  s.ik = {IkChain{"reach", {"upper", "fore"}, true, {}}};
  SkeletonKey a, b;
  a.frame = 1;
  a.ik["reach"] = {{200, 200}, 0.0};
  b.frame = 11;
  b.ik["reach"] = {{200, 200}, 1.0};
  s.keys = {a, b};
  const SkeletonEvaluator e(s, Interpolation::linear);
  const std::vector<BoneMatrix> fk = e.world_at(1.0);
  EXPECT_NEAR(fk[1](s.bones[1].tail).x, 280.0, 1e-12);  // mix 0: forward kinematics
  const std::vector<BoneMatrix> ik = e.world_at(11.0);
  EXPECT_NEAR(ik[1](s.bones[1].tail).x, 200.0, 1e-9);  // mix 1: at the target
  EXPECT_NEAR(ik[1](s.bones[1].tail).y, 200.0, 1e-9);
  // The hand rides on the forearm.
  EXPECT_NEAR(distance(ik[2](s.bones[2].head), ik[1](s.bones[1].tail)),
              distance(s.bones[2].head, s.bones[1].tail), 1e-9);
  // Half way, half the rotations.
  const std::vector<BoneMatrix> half = e.world_at(6.0);
  const Vec2 d_ik = ik[0](s.bones[0].tail) - s.bones[0].head;
  const Vec2 d_half = half[0](s.bones[0].tail) - s.bones[0].head;
  EXPECT_NEAR(std::atan2(d_half.y, d_half.x), 0.5 * std::atan2(d_ik.y, d_ik.x), 1e-9);
}

}  // namespace
}  // namespace morphox
