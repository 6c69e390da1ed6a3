#pragma once
/// Checking a rendered frame against the exact deformation.

#include <cstddef>
#include <string>

#include "morphox/export.h"
#include "morphox/shot.h"

namespace morphox {

/// |F(x) − y| over a frame's pixels, in canvas pixels.
struct FrameVerification {
  std::size_t pixels = 0;  ///< claimed pixels where F is defined (the errors measured)
  double max_px = 0.0;     ///< 0 when pixels = 0
  double median_px = 0.0;  ///< the upper median (element pixels / 2 in sorted order)
};

/// Renders the st pass of `frame` and, for every pixel y whose centre a drawn triangle claims,
/// evaluates the exact deformation F at the source point x = st(y) it shows (mean value: the
/// exact formula; harmonic: the FEM solution; green: the partial-cage map of x's branch):
/// what the mesh approximation costs (README "Checking the map"). Forward mapping only:
/// throws std::logic_error for `mapping: inverse`. Deterministic for any thread count.
/// A single-image scene only: throws std::invalid_argument for a shot of layers (verify each
/// layer by its name, below).
MORPHOX_API FrameVerification verify(const Shot& shot, int frame);

/// The same for layer `layer` of a shot of layers, where the frame places it (its offset, its
/// parents' deformation): |F(x) − y| in output pixels, F the layer's exact map at its placed
/// pose. Throws std::invalid_argument for a name the shot does not have (or a single-image
/// scene), std::logic_error for a layer with `mapping: inverse`.
MORPHOX_API FrameVerification verify(const Shot& shot, int frame, const std::string& layer);

}  // namespace morphox
