#include "renderer/image/image_limits.h"

namespace morphox {

std::string source_size_error(std::int64_t width, std::int64_t height) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width <= 0 || height <= 0) return "its header claims an empty size (" + size + ")";
  if (width > kMaxSourceSide || height > kMaxSourceSide || width * height > kMaxSourcePixels) {
    return "its header claims " + size + " pixels, more than morphox reads (at most " +
           std::to_string(kMaxSourceSide) + " a side and " + std::to_string(kMaxSourcePixels) +
           " pixels, e.g. 16384 x 16384); not read";
  }
  return "";
}

}  // namespace morphox
