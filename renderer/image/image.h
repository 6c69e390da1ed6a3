#pragma once
/// In-memory images: linear-light, premultiplied float RGBA, row-major, top row first.

#include <cstddef>
#include <vector>

#include "renderer/image/default_init_allocator.h"

namespace morphox {

struct Image {
  int width = 0;
  int height = 0;
  /// width × height × 4 floats: R, G, B, A (premultiplied)
  std::vector<float, DefaultInitAllocator<float>> pixels;

  Image() = default;
  /// A transparent black image.
  Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0.0f) {}

  /// An image whose pixels the caller overwrites before reading them.
  static Image uninitialised(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    image.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
    return image;
  }

  float* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 4; }
  const float* at(int x, int y) const { return pixels.data() + (std::size_t(y) * width + x) * 4; }
};

/// Read-only access to an Image's pixels, passed by value into per-pixel loops: its fields stay
/// in registers there, where a reference to the Image would be re-read after every store.
struct ImageView {
  const float* pixels = nullptr;
  int width = 0;
  int height = 0;

  ImageView() = default;
  ImageView(const Image& image)  // NOLINT: implicit, so samplers take either
      : pixels(image.pixels.data()), width(image.width), height(image.height) {}

  const float* at(int x, int y) const { return pixels + (std::size_t(y) * width + x) * 4; }
};

}  // namespace morphox
