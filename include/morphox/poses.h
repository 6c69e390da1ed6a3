#pragma once
/// The cage's pose at any frame: a scene's timeline evaluated (docs/scene-format.md, timeline;
/// docs/math.md §5).

#include <memory>
#include <string>
#include <vector>

#include "morphox/export.h"
#include "morphox/scene.h"
#include "morphox/vec2.h"

namespace morphox {

/// The poses of a scene's timeline. Built once (the key poses resolved, the splines laid out,
/// ARAP's triangulation and factorisation precomputed when a segment uses `arap`), then asked
/// for any number of frames. Immutable: pose_at may be called from several threads at once, and
/// copies share what was built.
class MORPHOX_API PoseTimeline {
 public:
  /// The timeline of `scene`: one load_scene returned, or one built in code that keeps the
  /// format's rules (every pose with one position per cage vertex, key frames increasing).
  explicit PoseTimeline(const Scene& scene);
  ~PoseTimeline();
  PoseTimeline(const PoseTimeline&);
  PoseTimeline(PoseTimeline&&) noexcept;
  PoseTimeline& operator=(const PoseTimeline&);
  PoseTimeline& operator=(PoseTimeline&&) noexcept;

  /// The cage at `frame` (fractional frames allowed, as motion blur's sub-frames are): one
  /// position per cage vertex, in the user's vertex order, in source pixel space; the pose the
  /// renderer deforms the rest cage to. A key's pose exactly at its frame; before the first key
  /// and after the last, the nearest key's pose; empty when the scene has no keys. Depends only
  /// on the scene and the frame.
  Pose pose_at(double frame) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// A shot's layers on its canvas at any frame (docs/scene-format.md "Parents"): each layer's
/// cage at its own pose plus its placed offset, a child's carried by its parent's mean value
/// map. Built from the scene alone (its cages traced; a cage-less layer's image rectangle read
/// from the file's header), without preparing it. Immutable: cages_at may be called from
/// several threads at once, and copies share what was built.
class MORPHOX_API LayerPoses {
 public:
  /// The layers of `shot` (a scene with `layers:`, as load_scene returns it). Throws
  /// std::invalid_argument for a scene without layers, SceneError when a cage-less layer's
  /// image size cannot be read.
  explicit LayerPoses(const Scene& shot);
  ~LayerPoses();
  LayerPoses(const LayerPoses&);
  LayerPoses(LayerPoses&&) noexcept;
  LayerPoses& operator=(const LayerPoses&);
  LayerPoses& operator=(LayerPoses&&) noexcept;

  /// The layers' names, in the scene's order.
  const std::vector<std::string>& layers() const;

  /// Every layer's cage at `frame` (fractional frames allowed) in canvas pixels, in layers()
  /// order, each in its user vertex order (a cage-less layer: its image rectangle's corners,
  /// clockwise from (0, 0)). What `morphox poses` prints for a shot.
  std::vector<Pose> cages_at(double frame) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// One bone of a skeleton at a frame, in canvas pixels.
struct BonePose {
  std::string name;
  Vec2 head;
  Vec2 tail;
};

/// A scene's skeleton at any frame (docs/scene-format.md "Skeleton"): every bone's head and
/// tail after forward kinematics and IK. Immutable; copies share what was built.
class MORPHOX_API BonePoses {
 public:
  /// The skeleton of `scene` (one load_scene returned). Throws std::invalid_argument for a
  /// scene without `skeleton:`.
  explicit BonePoses(const Scene& scene);
  ~BonePoses();
  BonePoses(const BonePoses&);
  BonePoses(BonePoses&&) noexcept;
  BonePoses& operator=(const BonePoses&);
  BonePoses& operator=(BonePoses&&) noexcept;

  /// Every bone at `frame` (fractional frames allowed), in the file's order. What
  /// `morphox poses --bones` prints.
  std::vector<BonePose> bones_at(double frame) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace morphox
