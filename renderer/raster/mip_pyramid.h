#pragma once
/// A mip pyramid of the source for minification (docs/math.md §4.4): level k has
/// ceil(width / 2^k) × ceil(height / 2^k) texels, texel (i, j) of level k being the box average
/// of the source pixels of [i·2^k, (i+1)·2^k) × [j·2^k, (j+1)·2^k) that exist (texels on the
/// last column or row of an odd-sized level average fewer parents: the pyramid describes the
/// image inside its rectangle; the fade to transparent beyond it is the filter's, ewa.h).
/// Level 0 is the source itself and is not stored; the pyramid keeps levels 1 … down to 1 × 1.

#include <vector>

#include "morphox/image.h"
#include "morphox/settings.h"

namespace morphox {

struct MipPyramid {
  /// levels[k − 1] is level k; empty for a 1 × 1 source or when never built.
  std::vector<Image> coarser;

  int level_count() const { return 1 + int(coarser.size()); }
  /// Level k (0 = `source`).
  const Image& level(const Image& source, int k) const {
    return k == 0 ? source : coarser[std::size_t(k - 1)];
  }
};

/// Builds the pyramid of `source` (linear, premultiplied RGBA), each level by 2 × 2 box
/// averaging the one above it. Levels are computed in parallel rows; the result does not
/// depend on the thread count.
MipPyramid build_mip_pyramid(const Image& source);

/// Whether rendering with `filter` reads the pyramid (ewa, adaptive): built once per render.
inline bool filter_uses_pyramid(Filter filter) {
  return filter == Filter::ewa || filter == Filter::adaptive;
}

}  // namespace morphox
