#pragma once
/// In-memory images: linear-light, premultiplied float RGBA, row-major, top row first.

#include <cstddef>
#include <span>
#include <vector>

#include "morphox/detail/default_init_allocator.h"

namespace morphox {

/// An RGBA image of float samples: linear light, premultiplied alpha, 4 floats per pixel
/// (R, G, B, A), rows top to bottom, pixels left to right, no padding. Copyable and movable;
/// a value, not shared.
class Image {
 public:
  /// No pixels, 0 × 0.
  Image() = default;
  /// A transparent black image of width × height pixels (≥ 0 each).
  Image(int width, int height)
      : width_(width),
        height_(height),
        pixels_(std::size_t(width) * std::size_t(height) * 4, 0.0f) {}

  /// An image whose pixels the caller overwrites before reading them (their values are
  /// unspecified until then).
  static Image uninitialised(int width, int height) {
    Image image;
    image.width_ = width;
    image.height_ = height;
    image.pixels_.resize(std::size_t(width) * std::size_t(height) * 4);
    return image;
  }

  /// A size without pixels: what a frame whose passes omit rgba carries (pixels() is empty).
  static Image size_only(int width, int height) {
    Image image;
    image.width_ = width;
    image.height_ = height;
    return image;
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  /// width × height × 4 floats (empty for size_only).
  std::span<const float> pixels() const noexcept { return {pixels_.data(), pixels_.size()}; }
  std::span<float> pixels() noexcept { return {pixels_.data(), pixels_.size()}; }

  /// The 4 floats of pixel (x, y), 0 ≤ x < width, 0 ≤ y < height (unchecked).
  float* at(int x, int y) noexcept { return pixels_.data() + (std::size_t(y) * width_ + x) * 4; }
  const float* at(int x, int y) const noexcept {
    return pixels_.data() + (std::size_t(y) * width_ + x) * 4;
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<float, detail::DefaultInitAllocator<float>> pixels_;
};

/// An image's alpha channel alone (read_alpha, morphox/image_file.h): what tracing a cage reads,
/// a quarter of the image's memory.
struct AlphaPlane {
  int width = 0;
  int height = 0;
  /// width × height values, rows top to bottom, pixels left to right.
  std::vector<float> alpha;
};

}  // namespace morphox
