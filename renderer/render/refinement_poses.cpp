#include "renderer/render/refinement_poses.h"

#include <algorithm>

#include "scene/skinning.h"

namespace morphox {
namespace {

bool leaves_the_hull(const Interpolation interpolation, const Easing& ease) {
  if (interpolation == Interpolation::step) return false;
  if (interpolation != Interpolation::linear) return true;
  auto inside = [](double y) { return y >= 0.0 && y <= 1.0; };
  return !(inside(ease.bezier[1]) && inside(ease.bezier[3]));
}

}  // namespace

std::vector<Pose> refinement_poses(const Scene& scene, const TimelineEvaluator& timeline) {
  const std::vector<Key>& keys = scene.timeline.keys;
  const std::vector<Pose>& key_poses = timeline.key_poses();
  std::vector<double> sample_frames;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const Interpolation interpolation =
        keys[k].interpolation.value_or(scene.timeline.interpolation);
    if (!leaves_the_hull(interpolation, keys[k].ease)) continue;
    const double a = keys[k].frame, b = keys[k + 1].frame;
    for (int s = 1; s <= kSamplesPerCurvedSegment; ++s) {
      sample_frames.push_back(a + (b - a) * s / (kSamplesPerCurvedSegment + 1));
    }
  }
  std::vector<Pose> poses;
  auto add = [&](Pose pose) {
    if (pose == scene.cage) return;
    if (std::find(poses.begin(), poses.end(), pose) != poses.end()) return;
    poses.push_back(std::move(pose));
  };
  const Skinning* skin = timeline.skinning();
  for (std::size_t k = 0; k < key_poses.size(); ++k) {
    // Skinned, a key's cage is its pose on the skeleton of its frame.
    if (int(poses.size()) < kMaxRefinementPoses) {
      add(skin ? timeline.pose_at(double(keys[k].frame)) : key_poses[k]);
    }
  }
  if (skin) {
    // The rig moves the cage between its keys along rotations: sampled as curved segments.
    for (double frame : skin->sample_frames(kSamplesPerCurvedSegment))
      sample_frames.push_back(frame);
  }
  const std::size_t room = std::size_t(std::max(0, kMaxRefinementPoses - int(poses.size())));
  if (!sample_frames.empty() && room > 0) {
    // Evenly thinned when there are more samples than room.
    const std::size_t taken = std::min(room, sample_frames.size());
    for (std::size_t s = 0; s < taken; ++s) {
      add(timeline.pose_at(sample_frames[s * sample_frames.size() / taken]));
    }
  }
  return poses;
}

}  // namespace morphox
