#pragma once
/// Rendering one frame of the timeline: the top of the per-frame renderers (render_pose.h for
/// one pose, coverage.h for the coverage pass, frame_passes.h for the data passes).

#include <atomic>

#include "morphox/image.h"
#include "renderer/render/coverage.h"
#include "renderer/render/prepare.h"
#include "renderer/render/render_pose.h"

namespace morphox {

/// The canvas at `frame`: render_pose of the timeline's pose there or, with
/// settings.motion_blur, the premultiplied RGBA average of render_pose at every sample time
/// (motion_blur_sample_times; summed in sample order, so the result does not depend on the
/// thread count). `cancel` (core/cancel.h) is polled per band of rows (render_pose): set,
/// Cancelled.
Image render_frame(const PreparedScene& prepared, double frame,
                   const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
