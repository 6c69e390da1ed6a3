#pragma once
/// Key poses and their interpolation in time.

#include <vector>

#include "scene/scene.h"

namespace morphox {

using Pose = std::vector<Vec2>;  ///< one position per cage vertex, user order

/// Resolves every key's pose expression (from rest / previous / key, explicit vertices,
/// operations) into vertex positions. Index i belongs to scene.timeline.keys[i].
std::vector<Pose> resolve_key_poses(const Scene& scene);

/// The cage at `frame` (fractional frames allowed, for motion blur). Before the first key
/// and after the last, the nearest key's pose is held. Depends only on the scene and `frame`.
Pose pose_at(const Scene& scene, const std::vector<Pose>& key_poses, double frame);

}  // namespace morphox
