#pragma once
/// Rendering one pose of the cage: the deformed mesh rasterized with an exact per-triangle
/// inverse (forward mapping), or coordinates of every output pixel against the deformed cage
/// (inverse mapping, the seed's method).

#include <atomic>
#include <vector>

#include "morphox/image.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/prepare.h"
#include "scene/timeline.h"

namespace morphox {

/// The canvas for the cage `pose` (source pixel space, user vertex order), drawn with
/// `prepared.settings`, the picture translated by `shift` canvas pixels (deformed_mesh; for
/// inverse mapping the pose is translated, which every method's map reproduces). `cancel`
/// (core/cancel.h) is polled per band of rows: set, Cancelled.
Image render_pose(const PreparedScene& prepared, const Pose& pose, Vec2 shift = {0.0, 0.0},
                  const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
