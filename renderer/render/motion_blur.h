#pragma once
/// Motion blur (output.motion_blur): a frame is the average, in linear light, of renders of
/// the cage at sub-frame times inside the shutter interval (render_frame, frame_renderer.h).
/// Every sub-frame render reuses the prepared mesh and coordinate table; only the pose changes,
/// so the cost grows linearly with the sample count.

#include <vector>

#include "morphox/scene.h"

namespace morphox {

/// The sub-frame times for `frame`, in increasing order: `samples` times at the centres of
/// equal slices of the interval [frame − shutter/2, frame + shutter/2]. Deterministic (no
/// jitter); one sample (or a closed shutter) gives exactly `frame`.
std::vector<double> motion_blur_sample_times(const MotionBlurSettings& blur, double frame);

}  // namespace morphox
