#include "scene/timeline.h"

#include <algorithm>
#include <cmath>

#include "scene/easing.h"
#include "scene/pose_ops.h"

namespace morphox {

std::vector<Pose> resolve_key_poses(const Scene& scene) {
  std::vector<Pose> poses;
  poses.reserve(scene.timeline.keys.size());
  for (const Key& key : scene.timeline.keys) {
    const PoseSpec& spec = key.pose;
    Pose pose = scene.cage;
    switch (spec.base) {
      case PoseSpec::Base::rest:
        break;
      case PoseSpec::Base::previous:
        // The loader refuses `previous` on the first key; fall back to rest if it gets here.
        if (!poses.empty()) pose = poses.back();
        break;
      case PoseSpec::Base::key:
        for (std::size_t k = 0; k < poses.size(); ++k) {
          if (scene.timeline.keys[k].frame == spec.base_key_frame) pose = poses[k];
        }
        break;
      case PoseSpec::Base::vertices:
        pose = spec.vertices;
        break;
    }
    for (const PoseOperation& op : spec.operations) apply_pose_operation(scene, op, pose);
    poses.push_back(std::move(pose));
  }
  return poses;
}

Pose pose_at(const Scene& scene, const std::vector<Pose>& key_poses, double frame) {
  const std::vector<Key>& keys = scene.timeline.keys;
  const std::size_t count = std::min(keys.size(), key_poses.size());
  if (count == 0) return scene.cage;
  if (frame <= keys[0].frame) return key_poses[0];
  if (frame >= keys[count - 1].frame) return key_poses[count - 1];

  // The segment [k, k+1] containing the frame: the last key at or before it.
  std::size_t k = 0;
  while (k + 1 < count && keys[k + 1].frame <= frame) ++k;
  if (frame == keys[k].frame) return key_poses[k];

  const Key& left = keys[k];
  const Interpolation interpolation = left.interpolation.value_or(scene.timeline.interpolation);
  if (interpolation == Interpolation::step) return key_poses[k];

  // Linear (also the stand-in for methods the loader refuses, so this stays total).
  const double s_raw = (frame - left.frame) / double(keys[k + 1].frame - left.frame);
  const double s = apply_easing(left.ease, s_raw);
  const Pose& a = key_poses[k];
  const Pose& b = key_poses[k + 1];
  Pose pose(std::min(a.size(), b.size()));
  for (std::size_t i = 0; i < pose.size(); ++i) pose[i] = a[i] + s * (b[i] - a[i]);
  return pose;
}

}  // namespace morphox
