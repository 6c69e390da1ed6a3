#pragma once
/// A skinned cage (docs/scene-format.md "Skeleton", docs/math.md §5.5): each cage vertex bound
/// to bones with weights, moved by the linear blend of their world maps; keyed vertex poses
/// add their offsets from rest afterwards, as corrections.

#include <span>
#include <vector>

#include "morphox/scene.h"
#include "scene/bone_heat.h"
#include "scene/skeleton.h"

namespace morphox {

/// The weights of the skinned `scene`'s cage (user order) on `scene.skeleton`'s bones (file
/// order): a vertex in `weights.vertices` has those, normalised; else one in a group of
/// `weights.groups` has weight 1 on that bone (the last such group by name); else bone heat
/// on the rest cage (bones taken to the cage's source pixels by the skin offset at its first
/// key). Requires a validated scene with a skeleton and a cage.
VertexBoneWeights skin_weights(const Scene& scene);

/// Linear blend skinning: out_i = Σ_b w_ib·world_b(points_i).
void skin_points(std::span<const Vec2> points, const VertexBoneWeights& weights,
                 std::span<const BoneMatrix> world, std::span<Vec2> out);

/// What skins one scene's cage, built once (weights computed) and then queried per frame.
class Skinning {
 public:
  /// `scene.skinned` must hold.
  explicit Skinning(const Scene& scene);

  /// The cage at `frame` for the keyed vertex pose `keyed` (the timeline's, same size as the
  /// rest cage): skinned rest + (keyed − rest).
  Pose apply(const Pose& keyed, double frame) const;

  const SkeletonEvaluator& skeleton() const { return skeleton_; }
  const VertexBoneWeights& weights() const { return weights_; }

  /// Frames at which the skinned cage is worth sampling for mesh refinement: the skeleton's
  /// key frames and `per_segment` evenly spaced frames inside each segment that moves.
  std::vector<double> sample_frames(int per_segment) const;

 private:
  SkeletonEvaluator skeleton_;
  VertexBoneWeights weights_;
  Pose rest_;
  Keyed<Vec2> offset_;
};

}  // namespace morphox
