#include "renderer/trace/run_dilation.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "tests/renderer/trace/run_grid_support.h"

namespace morphox::trace {
namespace {

// dilate: the cells within the threshold of a pixel's cells, by the exact distance transform.
TEST(RunDilation, MatchesTheDistanceTransform) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE(trial);
    const int scale = trial % 3 == 0 ? 1 : 4;
    const CellGrid pixels = random_grid(rng, 8 + trial % 9, 7 + trial % 6);
    CellGrid cells(pixels.width * scale, pixels.height * scale);
    for (int y = 0; y < cells.height; ++y) {
      for (int x = 0; x < cells.width; ++x) cells.set(x, y, pixels.in(x / scale, y / scale));
    }
    const std::vector<std::int64_t> d2 = squared_distance_transform(cells);
    for (const std::int64_t threshold : {0, 1, 2, 5, 17, 40, 200}) {
      CellGrid within(cells.width, cells.height);
      for (std::size_t i = 0; i < d2.size(); ++i) within.cells[i] = d2[i] <= threshold;
      expect_same_cells(dilate(to_runs(pixels), scale, threshold, cells.width, cells.height),
                        within);
    }
  }
}

}  // namespace
}  // namespace morphox::trace
