#pragma once
/// Checking a rendered frame's map against the exact deformation (`morphox verify`): the
/// frame's st pass gives, for every canvas pixel whose centre a drawn triangle claims, the
/// source point x it shows; the exact map F (exact_map.h, at the frame's pose) must take x back
/// to that pixel centre.

#include <cstddef>

#include "morphox/scene.h"
#include "morphox/verify.h"
#include "renderer/render/prepare.h"

namespace morphox {

/// Renders the st pass of `frame` (only that pass, whatever scene.output.passes says) and
/// compares every claimed pixel (a drawn triangle owns its centre) where F is defined:
/// harmonic inside the rest cage, green inside it or beyond an open edge, mean value
/// everywhere. F includes the canvas offset. Forward mapping only (`prepared` from
/// prepare_scene of the same scene). Deterministic for any thread count.
FrameVerification verify_frame(const PreparedScene& prepared, double frame);

/// The same for the cage `pose` drawn translated by `shift` canvas pixels (a shot's layer where
/// place_layers puts it: F is then followed by that translation).
FrameVerification verify_pose(const PreparedScene& prepared, const Pose& pose,
                              Vec2 shift = {0.0, 0.0});

}  // namespace morphox
