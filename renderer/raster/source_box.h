#pragma once
/// Boxes of source positions, for samplers with a fast path for positions well inside the image
/// (BilinearSampler, AdaptiveSampler): they offer interior(box), whether every position in the
/// box may take it, and inside(p), the sample at such a position without the per-sample edge
/// tests. A renderer asks once per triangle (mesh_snapping.h's source_box).

#include "morphox/vec2.h"

namespace morphox {

/// An axis-aligned box [low, high] of source positions (source pixel space).
struct SourceBox {
  Vec2 low;
  Vec2 high;

  /// Whether the box lies in [x0, x1) × [y0, y1) with a margin (1/1024 px) that absorbs the
  /// rounding of positions computed inside it by other means. NaN fails.
  bool within(double x0, double y0, double x1, double y1) const {
    constexpr double kMargin = 1.0 / 1024.0;
    return low.x >= x0 + kMargin && low.y >= y0 + kMargin && high.x <= x1 - kMargin &&
           high.y <= y1 - kMargin;
  }
};

}  // namespace morphox
