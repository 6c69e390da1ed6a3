#pragma once
/// Data passes rendered alongside RGBA (`output.passes`, EXR only): what a compositor needs to
/// re-apply or check the warp. Conventions (channel names, origin, pixel centres, signs) are in
/// docs/passes.md. Forward mapping only (`mapping: inverse` with data passes is refused when the
/// scene is loaded).

#include <vector>

#include "morphox/detail/default_init_allocator.h"
#include "morphox/image.h"
#include "morphox/scene.h"
#include "renderer/image/image_io.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/prepare.h"
#include "renderer/render/render_settings.h"

namespace morphox {

/// Per-pixel planes, width × height each, row-major, top row first; a plane is empty when its
/// pass was not requested.
struct FramePasses {
  /// A plane's storage (not cleared when sized: the renderer writes every value).
  using Plane = std::vector<float, detail::DefaultInitAllocator<float>>;

  int width = 0;
  int height = 0;
  /// st: the source position each pixel centre shows, 2 floats per pixel (s, t), Nuke STMap
  /// convention: normalised over the source image, origin at its bottom-left corner, so source
  /// pixel (i, j) (j counted from the top) has its centre at ((i + 0.5) / W, 1 − (j + 0.5) / H).
  /// Taken from the triangle that owns the pixel centre in the RGBA render, with the same exact
  /// per-triangle inverse. (0, 0) where no drawn triangle claims the pixel centre.
  Plane st;
  /// coverage: fraction of the pixel covered by the warped region, 1 float per pixel
  /// (render_coverage).
  Plane coverage;
  /// motion: forward motion vectors to frame + 1, in canvas pixels, 2 floats per pixel (u, v)
  /// in Nuke's orientation: u to the right, v UP (the negated y-down displacement). For the
  /// point shown at a pixel centre: its canvas position at frame + 1 (the same point of the
  /// same mesh triangle, interpolated from that frame's deformed vertices) minus the centre.
  /// (0, 0) where no drawn triangle claims the pixel centre.
  Plane motion;
};

/// The frame's RGBA and the data passes settings.passes asks for.
struct RenderedFrame {
  /// render_frame (motion blur included); no pixels (but width and height set) when `rgba` is
  /// not among the passes.
  Image rgba;
  /// The data passes, of the pose at `frame` itself (the shutter centre under motion blur).
  FramePasses passes;
};

/// The frame with the passes `prepared.settings.passes` asks for. `cancel` (core/cancel.h) is
/// polled per band of rows: set, Cancelled.
RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame,
                                       const std::atomic<bool>* cancel = nullptr);

/// The frame with the passes `passes` asks for instead. The data passes (and the RGBA, unless
/// motion blurred) come from one deformed mesh (deformed_mesh of the pose at `frame`), drawn
/// once.
RenderedFrame render_frame_with_passes(const PreparedScene& prepared, double frame,
                                       const std::vector<Pass>& passes,
                                       const std::atomic<bool>* cancel = nullptr);

/// The data passes among `passes` (st, coverage, motion; rgba is ignored) of `deformed`, the
/// prepared mesh deformed to the pose at `frame` (deformed_mesh; forward mapping), whose owners
/// this finds (`verify` reads them with st). Motion deforms the vertices to the pose at
/// frame + 1 too. With `rgba`, the mesh's RGBA (render_pose of the pose) is drawn into it in
/// the same pass over the mesh.
FramePasses render_data_passes(const PreparedScene& prepared, DeformedMesh& deformed, double frame,
                               const std::vector<Pass>& passes, Image* rgba = nullptr);

/// Same, with the canvas vertices the motion pass moves to given (`next`, one per mesh vertex:
/// the mesh at frame + 1 as the caller places it, e.g. a shot's layer); ignored without motion.
FramePasses render_data_passes(const PreparedScene& prepared, DeformedMesh& deformed,
                               std::span<const Vec2> next, const std::vector<Pass>& passes,
                               Image* rgba = nullptr);

/// Whether `passes` holds `pass`.
bool wants_pass(const std::vector<Pass>& passes, Pass pass);

/// The EXR layers of the non-empty planes of `passes` (they refer to its memory): st.s, st.t;
/// coverage.A; forward.u, forward.v (docs/passes.md).
std::vector<DataLayer> exr_layers(const FramePasses& passes);

}  // namespace morphox
