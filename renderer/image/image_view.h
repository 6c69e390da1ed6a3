#pragma once
/// A by-value view of an Image for per-pixel loops.

#include <cstddef>

#include "morphox/image.h"

namespace morphox {

/// Read-only access to an Image's pixels, passed by value into per-pixel loops: its fields stay
/// in registers there, where a reference to the Image would be re-read after every store.
struct ImageView {
  const float* pixels = nullptr;
  int width = 0;
  int height = 0;

  ImageView() = default;
  ImageView(const Image& image)  // NOLINT: implicit, so samplers take either
      : pixels(image.pixels().data()), width(image.width()), height(image.height()) {}

  const float* at(int x, int y) const { return pixels + (std::size_t(y) * width + x) * 4; }
};

}  // namespace morphox
