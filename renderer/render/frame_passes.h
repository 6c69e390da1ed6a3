#pragma once
/// Data passes rendered alongside RGBA (`output.passes`, EXR only): what a compositor needs to
/// re-apply or check the warp. Conventions are in docs/passes.md.

#include <vector>

#include "renderer/image/image.h"
#include "renderer/render/prepare.h"
#include "scene/scene.h"

namespace morphox {

/// Per-pixel planes, width × height each, row-major, top row first; a plane is empty when its
/// pass was not requested.
struct FramePasses {
  int width = 0;
  int height = 0;
  /// st: the source position each pixel shows, 2 floats per pixel (s, t), Nuke STMap
  /// convention (normalised 0–1 over the source, origin bottom-left).
  std::vector<float> st;
  /// coverage: fraction of the pixel covered by the warped region, 1 float per pixel.
  std::vector<float> coverage;
  /// motion: forward motion vectors in pixels to the next frame, 2 floats per pixel (u, v).
  std::vector<float> motion;
};

/// The frame's RGBA (as render_frame) and the data passes `scene.output.passes` asks for.
struct RenderedFrame {
  Image rgba;
  FramePasses passes;
};

RenderedFrame render_frame_with_passes(const PreparedScene& prepared, const Scene& scene,
                                       double frame);

}  // namespace morphox
