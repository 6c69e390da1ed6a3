#include "renderer/raster/mip_pyramid.h"

#include "core/parallel.h"
#include "renderer/raster/rgba.h"

namespace morphox {
namespace {

// The half-size level below `fine`: each texel the mean of those of its 2 × 2 parents that exist
// (an odd-sized level's last column or row has fewer).
Image halve(const Image& fine) {
  const int w = (fine.width() + 1) / 2, h = (fine.height() + 1) / 2;
  Image coarse = Image::uninitialised(w, h);
  parallel_for_blocks(0, std::size_t(h), 16, [&](std::size_t row_begin, std::size_t row_end) {
    for (std::size_t row = row_begin; row < row_end; ++row) {
      const int y0 = 2 * int(row), y1 = y0 + 1;
      for (int col = 0; col < w; ++col) {
        const int x0 = 2 * col, x1 = x0 + 1;
        const int xb = x1 < fine.width() ? x1 : x0, yb = y1 < fine.height() ? y1 : y0;
        // Missing parents repeat the existing ones, so the mean is over those; pairwise sums keep
        // a constant level exactly constant.
        const Rgba sum = (load_rgba(fine.at(x0, y0)) + load_rgba(fine.at(xb, y0))) +
                         (load_rgba(fine.at(x0, yb)) + load_rgba(fine.at(xb, yb)));
        store_rgba(0.25f * sum, coarse.at(col, int(row)));
      }
    }
  });
  return coarse;
}

}  // namespace

MipPyramid build_mip_pyramid(const Image& source) {
  MipPyramid pyramid;
  const Image* fine = &source;
  while (fine->width() > 1 || fine->height() > 1) {
    pyramid.coarser.push_back(halve(*fine));
    fine = &pyramid.coarser.back();
  }
  return pyramid;
}

}  // namespace morphox
