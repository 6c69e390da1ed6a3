#pragma once
/// `canvas: {size: fit, margin: M}` (docs/scene-format.md "canvas"): the output window that
/// holds every drawn pixel of every frame of the range (motion blur's sub-frames included),
/// plus M pixels on each side, in whole pixels.

#include <limits>
#include <span>

#include "morphox/scene.h"
#include "renderer/render/layered_shot.h"
#include "renderer/render/prepare.h"

namespace morphox {

/// The canvas-space box of what a render draws, growing as poses are added.
struct DrawnBounds {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();
  bool empty() const { return !(x0 <= x1 && y0 <= y1); }
  void add(Vec2 p);
};

/// Adds to `bounds` the vertices of the triangles of `prepared`'s mesh that its frames draw,
/// at `vertices` (one per mesh vertex, canvas pixels; forward mapping).
void add_drawn_vertices(const PreparedScene& prepared, std::span<const Vec2> vertices,
                        DrawnBounds& bounds);

/// Adds to `bounds` the region `prepared` draws for `pose` translated by `shift`, in its
/// canvas's pixels (its settings' canvas offset applied): the vertices of the drawn triangles
/// of the deformed mesh (forward mapping; the drawn region is their union), or the posed cage
/// (inverse mapping, which draws its interior). Throws SceneError for what has no bound (inverse
/// mapping with `exterior: deform` draws wherever the map lands in the source).
void add_drawn_bounds(const PreparedScene& prepared, const Scene& scene, const Pose& pose,
                      Vec2 shift, DrawnBounds& bounds);

/// The window of whole pixels holding every pixel that `bounds` touches, grown by `margin`
/// pixels on each side: origin floor(x0 − margin), far edge ceil(x1 + margin). An empty bound
/// gives a 1 × 1 window at the origin. Throws SceneError at `canvas.size` when the window is
/// beyond what morphox renders (image_limits.h).
ShotWindow window_around(const DrawnBounds& bounds, double margin, const Scene& scene);

/// The fitted window of a single-image scene prepared for it (its canvas is then the source's
/// size): every frame of scene.timeline.frames at each motion blur sample time.
ShotWindow fit_window(const PreparedScene& prepared, const Scene& scene);

/// The fitted window of a shot over its frames: every layer visible at a sample time, at its
/// placement then.
ShotWindow fit_window(const PreparedShot& shot);

/// Makes `prepared` render the window: its canvas size, and the offset that puts canvas point
/// window.origin (source pixels plus the scene's canvas.offset) at output pixel (0, 0).
void apply_window(PreparedScene& prepared, const Scene& scene, const ShotWindow& window);

}  // namespace morphox
