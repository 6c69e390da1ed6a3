#pragma once
/// Rendering one frame: the deformed mesh rasterized with an exact per-triangle inverse
/// (forward mapping), or coordinates of every output pixel against the deformed cage
/// (inverse mapping, the seed's method).

#include <cstdint>
#include <vector>

#include "renderer/image/image.h"
#include "renderer/render/prepare.h"
#include "scene/scene.h"
#include "scene/timeline.h"

namespace morphox {

/// The canvas for the cage `pose` (source pixel space, user vertex order).
Image render_pose(const PreparedScene& prepared, const Scene& scene, const Pose& pose);

/// The canvas at `frame`: render_pose of the timeline's pose there, or with
/// output.motion_blur the average of the sub-frame renders (render_motion_blurred).
Image render_frame(const PreparedScene& prepared, const Scene& scene, double frame);

/// Deformed mesh vertices for `pose` in canvas pixel space (forward mapping only).
std::vector<Vec2> deformed_canvas_vertices(const PreparedScene& prepared, const Scene& scene,
                                           const Pose& pose);

/// How many drawn triangles claim each canvas pixel centre (forward mapping; diagnostics and
/// tests: 1 everywhere inside an injectively deformed region).
std::vector<std::int32_t> coverage_counts(const PreparedScene& prepared, const Scene& scene,
                                          const Pose& pose);

/// Fraction of each canvas pixel (width × height, row-major) covered by the rendered region of
/// `pose`: the `coverage` pass. Exact area where the region's boundary (the deformed edge of
/// the drawn mesh, or the pose polygon for inverse mapping) crosses a pixel, else 1 inside and
/// 0 outside; the same weights render_pose gives the RGBA there (without sampling.feather,
/// which is a look, not geometry).
std::vector<float> render_coverage(const PreparedScene& prepared, const Scene& scene,
                                   const Pose& pose);

}  // namespace morphox
