#pragma once
/// Forward kinematics of a skeleton (docs/math.md §5.4): bone transforms keyed and
/// interpolated in time, each bone's world map its parent's after its own keyed transform about
/// its rest head. Pure: built from the scene's `skeleton:` alone.

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "morphox/scene.h"

namespace morphox {

/// An affine map of the canvas: p ↦ L·p + t.
struct BoneMatrix {
  double xx = 1.0, xy = 0.0, yx = 0.0, yy = 1.0;  ///< L
  Vec2 t{0.0, 0.0};
  Vec2 operator()(Vec2 p) const { return {xx * p.x + xy * p.y + t.x, yx * p.x + yy * p.y + t.y}; }
  /// L·v (a direction).
  Vec2 linear(Vec2 v) const { return {xx * v.x + xy * v.y, yx * v.x + yy * v.y}; }
};

/// a ∘ b: first b, then a.
BoneMatrix compose(const BoneMatrix& a, const BoneMatrix& b);

/// The bone's own keyed map: p ↦ head + translate + R(rotate)·S·(p − head), S scaling by
/// scale.x along the rest bone (head → tail) and scale.y across it, R counter-clockwise on
/// screen (y down).
BoneMatrix bone_local_matrix(const Bone& bone, const BoneTransform& transform);

/// Each bone's parent index (-1 for a root) and an order with every parent before its
/// children. Throws std::invalid_argument for an unknown parent or a cycle (validation refuses
/// both first, located).
struct BoneHierarchy {
  std::vector<int> parent;
  std::vector<std::size_t> order;
};
BoneHierarchy bone_hierarchy(const Skeleton& skeleton);

/// The world maps from the bones' own maps: W_b = W_parent(b) ∘ local_b.
std::vector<BoneMatrix> forward_kinematics(const BoneHierarchy& hierarchy,
                                           std::span<const BoneMatrix> local);

/// The rotations (radians, pixel axes: positive turns x toward y, clockwise on screen) of a
/// two-bone chain root → joint → tip that bring the tip to `target`: exactly when
/// |l1 − l2| ≤ |target − root| ≤ l1 + l2 (l1 = |joint − root|, l2 = |tip − joint|), else to the
/// nearest reachable point on the ray from the root toward the target (the chain straight or
/// folded, pointing at it). The joint bends to the named side: `clockwise` makes the turn from
/// the upper bone to the lower one clockwise on screen. `upper` turns the whole chain about
/// the root, then `lower` the lower bone about the moved joint.
struct TwoBoneSolution {
  double upper = 0.0;
  double lower = 0.0;
};
TwoBoneSolution two_bone_ik(Vec2 root, Vec2 joint, Vec2 tip, Vec2 target, bool clockwise);

/// Applies a two-bone constraint to world maps after forward kinematics: bone `upper` and every
/// bone it carries turn about its head by mix·upper, then `lower` and its descendants about its
/// (moved) head by mix·lower (mix = 0: forward kinematics; 1: the IK solution).
void solve_two_bone_ik(const std::vector<Bone>& bones, const BoneHierarchy& hierarchy,
                       std::size_t upper, std::size_t lower, bool clockwise, const IkTarget& target,
                       std::vector<BoneMatrix>& world);

/// The keyed skeleton of one scene, evaluated at any frame. Immutable after construction.
///
/// Each key is a whole pose (bones it does not name at rest); every channel of every bone
/// (rotate, translate.x, translate.y, scale.x, scale.y; an IK constraint's target x, y and mix)
/// interpolates between consecutive keys
/// with the segment's interpolation (step, linear, catmull-rom, tcb; the timeline's default
/// when the key gives none, `arap` meaning linear) and easing, as vertex keys do. Angles are
/// interpolated as the numbers keyed (no shortest path).
class SkeletonEvaluator {
 public:
  SkeletonEvaluator() = default;
  SkeletonEvaluator(const Skeleton& skeleton, Interpolation default_interpolation);

  std::size_t bone_count() const { return bones_.size(); }
  const std::vector<Bone>& bones() const { return bones_; }
  const BoneHierarchy& hierarchy() const { return hierarchy_; }
  /// The index of bone `name`, or -1.
  int bone_index(const std::string& name) const;

  /// Every bone's keyed transform at `frame` (held before the first key and after the last;
  /// no keys: rest).
  std::vector<BoneTransform> transforms_at(double frame) const;
  /// Every IK constraint's target and mix at `frame` (mix clamped to [0, 1]).
  std::vector<IkTarget> ik_at(double frame) const;
  /// Every bone's world map at `frame` (rest: the identity): forward kinematics, then each IK
  /// constraint in file order.
  std::vector<BoneMatrix> world_at(double frame) const;

  /// The key frames, and whether segment k (key k → k+1) is other than step.
  const std::vector<double>& key_frames() const { return times_; }
  bool segment_moves(std::size_t k) const;

 private:
  std::vector<double> channels_at(double frame) const;

  std::vector<Bone> bones_;
  std::vector<IkChain> ik_;
  std::vector<std::array<int, 2>> chains_;  // per constraint: upper, lower bone index
  BoneHierarchy hierarchy_;
  std::vector<double> times_;
  std::vector<Interpolation> interpolation_;   // per key
  std::vector<Easing> ease_;                   // per key
  std::vector<TcbParameters> tcb_;             // per key
  std::vector<std::vector<double>> channels_;  // per key: 5 per bone, then 3 per constraint
};

}  // namespace morphox
