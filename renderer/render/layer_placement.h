#pragma once
/// Where a shot's layers are at any time (docs/scene-format.md "Parents"): a layer without a
/// parent at its own pose plus its keyed offset; a child at its own pose plus its offset in its
/// parent's rest space, each vertex then carried by the mean value map from the parent's rest
/// cage to the parent's cage at that time. Built from the scene alone (a cage-less layer's
/// image header is read for its rectangle; no pixels, no mesh), so that `poses` places layers
/// without preparing them; a prepared shot (layered_shot.h) holds one.

#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "morphox/scene.h"
#include "morphox/vec2.h"
#include "scene/skeleton.h"
#include "scene/timeline.h"

namespace morphox {

/// No parent (LayerMotion::parent).
inline constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();

/// Layer `index` of `shot` as it is prepared and placed: layer_scene's single-image scene
/// (canvas offset 0: the shot places it), and a layer without a cage given its image rectangle
/// as a mean value cage with `exterior: clear` (drawn by the same mesh renderer as any other,
/// and carried by its parent). Throws SceneError at `image:` when that image's size cannot be
/// read.
Scene layer_render_scene(const Scene& shot, std::size_t index);

/// What moves one layer: its own keys and the rest cage its children are carried from.
struct LayerMotion {
  TimelineEvaluator timeline;   ///< its own keys, in its source pixels
  std::vector<Vec2> rest_cage;  ///< in its source pixels
  std::size_t parent = kNoParent;
  /// `attach:`: the bone (index into the skeleton) whose world map carries the layer rigidly;
  /// -1 = none.
  int attach = -1;
};

/// What moves every layer of a shot.
struct ShotMotion {
  std::vector<LayerMotion> layers;  ///< the scene's layer order
  /// Layer indices with every parent before its children (the order they are placed in).
  std::vector<std::size_t> placement_order;
  /// The shot's skeleton (shared: skinned layers' timelines hold their own); null = none.
  std::shared_ptr<const SkeletonEvaluator> skeleton;
};

/// The motion of `shot`'s layers from `layers[i]`'s timeline and rest cage (a prepared shot's:
/// parent, attached bone and order are resolved here). Throws std::invalid_argument for an unknown
/// parent or a cycle (which validation refuses first, located).
ShotMotion shot_motion(const Scene& shot, std::vector<LayerMotion> layers);

/// The same from the scene alone (its cages traced): each layer's layer_render_scene and
/// timeline. Throws as layer_render_scene and the above.
ShotMotion shot_motion(const Scene& shot);

/// Where a layer is at a time. It is drawn as its mesh deformed to `pose` and translated by
/// `shift` onto the output window (render_pose, deformed_mesh); `cage` is its cage on the
/// shot's canvas (what its children are carried by, and what `poses` prints).
struct LayerPlacement {
  Pose pose;
  Vec2 shift{0.0, 0.0};
  Pose cage;
  /// Where the layer's source pixel (0, 0) lands on the canvas, parents' offsets included.
  Vec2 offset{0.0, 0.0};
};

/// Every layer's placement at `time` (an attached layer: its own pose plus offset, carried by
/// its bone's world map; a skinned one is skinned by its timeline), for an output window whose
/// pixel (0, 0) is canvas pixel `window_origin`.
std::vector<LayerPlacement> place_layers(const Scene& shot, const ShotMotion& motion, double time,
                                         Vec2 window_origin = {0.0, 0.0});

/// The mean value map from the cage `rest` to the cage `posed` (same vertex count) at `point`:
/// Σ λ_i(point) posed_i with λ the mean value coordinates of `point` against `rest`, exact
/// (double) everywhere in the plane.
Vec2 mean_value_map(std::span<const Vec2> rest, std::span<const Vec2> posed, Vec2 point);

}  // namespace morphox
