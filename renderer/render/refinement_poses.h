#pragma once
/// The poses a scene's rest mesh is refined for (docs/math.md §4.2): the map error the frames
/// show is bounded where the mesh is checked against these.

#include <vector>

#include "morphox/scene.h"
#include "scene/timeline.h"

namespace morphox {

/// Most poses refinement_poses returns (each costs one map evaluation per checked point).
inline constexpr int kMaxRefinementPoses = 48;
/// Samples inside each segment whose in-betweens can leave the keys' convex hull.
inline constexpr int kSamplesPerCurvedSegment = 8;

/// The key poses of `timeline`, and, inside every segment whose poses are not a convex
/// combination of its two keys — catmull-rom, tcb and arap segments, and linear ones whose
/// easing overshoots (a Bézier y outside [0, 1]) — kSamplesPerCurvedSegment poses at evenly
/// spaced fractional frames; for a skinned scene (TimelineEvaluator::skinning), the cages at
/// the vertex keys' frames, and the skeleton's key frames and kSamplesPerCurvedSegment frames
/// inside each of its moving segments as samples. A linear segment needs no samples: its map is (1
/// − s)·F_a + s·F_b and so is the map's interpolation error, which therefore never exceeds the
/// keys' worst case. Exact duplicates and poses equal to the rest cage are dropped (their error is
/// the others' or zero); at most kMaxRefinementPoses are kept (samples thinned evenly first). With
/// no pose left (no keys, or only rest poses) the result is empty: such a scene is meshed with
/// the pose-independent coordinate criterion, so any pose rendered from it (render_pose) keeps
/// the accuracy of that criterion.
std::vector<Pose> refinement_poses(const Scene& scene, const TimelineEvaluator& timeline);

}  // namespace morphox
