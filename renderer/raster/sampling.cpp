#include "renderer/raster/sampling.h"

#include <cmath>
#include <stdexcept>

namespace morphox {

void sample(const Image& source, Filter filter, Vec2 p, float out[4]) {
  switch (filter) {
    case Filter::nearest:
      sample_nearest(source, p, out);
      return;
    case Filter::bilinear:
      sample_bilinear(source, p, out);
      return;
    case Filter::bicubic:
      store_rgba(bicubic_rgba(source, p), out);
      return;
    default:
      throw std::invalid_argument(
          "sample: the ewa and adaptive filters need a footprint (ewa_rgba, adaptive_rgba)");
  }
}

}  // namespace morphox
