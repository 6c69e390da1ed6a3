#include "scene/timeline.h"

#include <algorithm>
#include <cmath>

#include "scene/arap_interpolation.h"
#include "scene/easing.h"
#include "scene/hermite.h"
#include "scene/pose_ops.h"
#include "scene/skinning.h"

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

TimelineEvaluator::TimelineEvaluator() = default;
TimelineEvaluator::~TimelineEvaluator() = default;
TimelineEvaluator::TimelineEvaluator(const TimelineEvaluator&) = default;
TimelineEvaluator::TimelineEvaluator(TimelineEvaluator&&) noexcept = default;
TimelineEvaluator& TimelineEvaluator::operator=(const TimelineEvaluator&) = default;
TimelineEvaluator& TimelineEvaluator::operator=(TimelineEvaluator&&) noexcept = default;

TimelineEvaluator::TimelineEvaluator(const Scene& scene)
    : TimelineEvaluator(scene, resolve_key_poses(scene)) {}

TimelineEvaluator::TimelineEvaluator(const Scene& scene, std::vector<Pose> key_poses)
    : rest_(scene.cage), key_poses_(std::move(key_poses)) {
  const std::vector<Key>& keys = scene.timeline.keys;
  key_poses_.resize(std::min(keys.size(), key_poses_.size()));
  bool any_arap = false;
  bool sizes_match = true;
  for (std::size_t k = 0; k < key_poses_.size(); ++k) {
    times_.push_back(double(keys[k].frame));
    Segment segment{keys[k].interpolation.value_or(scene.timeline.interpolation), keys[k].ease};
    // The last key starts no segment, so its interpolation never matters.
    any_arap |= segment.interpolation == Interpolation::arap && k + 1 < key_poses_.size();
    segments_.push_back(segment);
    tcb_.push_back(keys[k].tcb);
    std::vector<double> channels;
    channels.reserve(2 * key_poses_[k].size());
    for (const Vec2& v : key_poses_[k]) {
      channels.push_back(v.x);
      channels.push_back(v.y);
    }
    channels_.push_back(std::move(channels));
    sizes_match &= key_poses_[k].size() == rest_.size();
  }
  if (any_arap && sizes_match) {
    auto arap = std::make_shared<ArapInterpolation>(rest_, key_poses_);
    if (arap->usable()) arap_ = std::move(arap);
  }
  if (scene.skinned && scene.skeleton && !rest_.empty()) {
    skin_ = std::make_shared<const Skinning>(scene);
  }
}

Pose TimelineEvaluator::pose_at(double frame) const {
  if (!skin_) return keyed_pose_at(frame);
  return skin_->apply(keyed_pose_at(frame), frame);
}

Pose TimelineEvaluator::keyed_pose_at(double frame) const {
  const std::size_t count = key_poses_.size();
  if (count == 0) return rest_;
  if (frame <= times_[0]) return key_poses_[0];
  if (frame >= times_[count - 1]) return key_poses_[count - 1];

  // The segment [k, k+1] containing the frame: the last key at or before it.
  const std::size_t k =
      std::size_t(std::upper_bound(times_.begin(), times_.end(), frame) - times_.begin()) - 1;
  if (frame == times_[k]) return key_poses_[k];

  const Segment& segment = segments_[k];
  if (segment.interpolation == Interpolation::step) return key_poses_[k];
  const double s = apply_easing(segment.ease, (frame - times_[k]) / (times_[k + 1] - times_[k]));
  const Pose& a = key_poses_[k];
  const Pose& b = key_poses_[k + 1];
  const std::size_t n = std::min(a.size(), b.size());

  switch (segment.interpolation) {
    case Interpolation::catmull_rom:
    case Interpolation::tcb: {
      const bool tcb = segment.interpolation == Interpolation::tcb;
      std::vector<double> out(2 * n);
      evaluate_spline_segment(
          times_, channels_,
          tcb ? std::span<const TcbParameters>(tcb_) : std::span<const TcbParameters>(), k, s, out);
      Pose pose(n);
      for (std::size_t i = 0; i < n; ++i) pose[i] = {out[2 * i], out[2 * i + 1]};
      return pose;
    }
    case Interpolation::arap:
      if (arap_) {
        const auto& parameters = arap_->key_parameters();
        std::vector<double> out(parameters[k].size());
        evaluate_spline_segment(times_, parameters, tcb_, k, s, out);
        return arap_->pose_from_parameters(out);
      }
      break;  // ARAP could not be set up for this cage: linear instead
    case Interpolation::step:
    case Interpolation::linear:
      break;
  }
  Pose pose(n);
  for (std::size_t i = 0; i < n; ++i) pose[i] = a[i] + s * (b[i] - a[i]);
  return pose;
}

Pose pose_at(const Scene& scene, const std::vector<Pose>& key_poses, double frame) {
  return TimelineEvaluator(scene, key_poses).pose_at(frame);
}

}  // namespace morphox
