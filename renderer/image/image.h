#pragma once
/// In-memory images: linear-light, premultiplied float RGBA, row-major, top row first.

#include <cstddef>
#include <vector>

namespace morphox {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  ///< width × height × 4 floats: R, G, B, A (premultiplied)

  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0.0f) {}

  float* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 4; }
  const float* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * 4; }
};

}  // namespace morphox
