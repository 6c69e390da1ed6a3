#pragma once
/// Key poses and their interpolation in time (docs/scene-format.md, docs/math.md §5).

#include <memory>
#include <vector>

#include "morphox/scene.h"

namespace morphox {

class ArapInterpolation;
class Skinning;

/// Resolves every key's pose expression (from rest / previous / key, explicit vertices,
/// operations) into vertex positions. Index i belongs to scene.timeline.keys[i].
std::vector<Pose> resolve_key_poses(const Scene& scene);

/// Evaluates the timeline of one scene: built once (key poses resolved, spline channels laid
/// out, ARAP triangulation and factorisation precomputed when a segment uses `arap`), then
/// queried for any frame. Immutable after construction, so `pose_at` may be called from many
/// threads at once; the result depends only on the scene and the frame.
///
/// Segment k (key k → key k+1) is shaped by key k: its `interpolation` (or the timeline's) and
/// its `ease`, applied to the local time s = (frame − frame_k)/(frame_{k+1} − frame_k).
/// - step: key k's pose until frame_{k+1};
/// - linear: straight lines per vertex;
/// - catmull-rom: non-uniform Catmull–Rom Hermite spline per vertex coordinate;
/// - tcb: Kochanek–Bartels with each key's tension/continuity/bias shaping its tangents;
/// - arap: per-triangle rotation angle and stretch, plus the vertex average, splined like tcb,
///   then one least-squares solve (see arap_interpolation.h).
/// Splines use natural end conditions at the first and last key.
class TimelineEvaluator {
 public:
  /// No keys: pose_at returns an empty pose.
  TimelineEvaluator();
  /// Resolves the key poses itself.
  explicit TimelineEvaluator(const Scene& scene);
  /// Uses already resolved key poses (index i belongs to scene.timeline.keys[i]).
  TimelineEvaluator(const Scene& scene, std::vector<Pose> key_poses);
  ~TimelineEvaluator();
  TimelineEvaluator(const TimelineEvaluator&);
  TimelineEvaluator(TimelineEvaluator&&) noexcept;
  TimelineEvaluator& operator=(const TimelineEvaluator&);
  TimelineEvaluator& operator=(TimelineEvaluator&&) noexcept;

  /// The cage at `frame` (fractional frames allowed, for motion blur). Before the first key
  /// and after the last, the nearest key's pose is held; at a key frame, the key's pose exactly.
  /// A skinned scene (Scene::skinned) has its rest cage skinned by the skeleton at `frame`,
  /// then the keyed pose's offsets from rest added (Skinning::apply).
  Pose pose_at(double frame) const;

  /// The skinning of a skinned scene, else null.
  const Skinning* skinning() const { return skin_.get(); }

  const std::vector<Pose>& key_poses() const { return key_poses_; }

  /// Whether every pose_at is an affine combination of the key poses (weights summing to 1,
  /// the same for every vertex): step, linear, catmull-rom and tcb segments with any easing
  /// are; an ARAP segment is not, nor a skinned pose (docs/math.md §4.8).
  bool poses_are_key_combinations() const { return arap_ == nullptr && skin_ == nullptr; }

 private:
  // The keyed vertex pose alone (no skinning).
  Pose keyed_pose_at(double frame) const;

  struct Segment {
    Interpolation interpolation = Interpolation::linear;
    Easing ease;
  };
  Pose rest_;
  std::vector<double> times_;                      // key frames
  std::vector<Segment> segments_;                  // per key: the segment starting there
  std::vector<TcbParameters> tcb_;                 // per key
  std::vector<Pose> key_poses_;                    // per key
  std::vector<std::vector<double>> channels_;      // per key: x0, y0, x1, y1, …
  std::shared_ptr<const ArapInterpolation> arap_;  // set when some segment uses arap
  std::shared_ptr<const Skinning> skin_;           // set for a skinned scene
};

/// The cage at `frame`: TimelineEvaluator(scene, key_poses).pose_at(frame). Convenient for
/// one-off queries; build a TimelineEvaluator once to evaluate many frames (ARAP precomputes).
Pose pose_at(const Scene& scene, const std::vector<Pose>& key_poses, double frame);

}  // namespace morphox
