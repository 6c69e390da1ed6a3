#pragma once
/// Rendering one frame of the timeline: the top of the per-frame renderers (render_pose.h for
/// one pose, coverage.h for the coverage pass).

#include "morphox/image.h"
#include "renderer/render/coverage.h"
#include "renderer/render/prepare.h"
#include "renderer/render/render_pose.h"

namespace morphox {

/// The canvas at `frame`: render_pose of the timeline's pose there, or with
/// settings.motion_blur the average of the sub-frame renders (render_motion_blurred).
Image render_frame(const PreparedScene& prepared, double frame);

}  // namespace morphox
