#pragma once
// Shared by the run-length region tests: random cell grids and the check that runs hold the
// same cells as a dense grid.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "renderer/trace/cell_grid.h"
#include "renderer/trace/run_grid.h"

namespace morphox::trace {

// Random grids of blobs, speckle and stripes (the shapes that make holes and pinches).
inline CellGrid random_grid(std::mt19937& rng, int width, int height) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  CellGrid g(width, height);
  const int kind = int(rng() % 3);
  const double density = 0.2 + 0.6 * u(rng);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool in = false;
      if (kind == 0) in = u(rng) < density;
      if (kind == 1)
        in = std::hypot(x - width / 2.0, y - height / 2.0) < width / 3.0 && u(rng) < 0.9;
      if (kind == 2) in = ((x + 2 * y) / 3) % 3 != 0 && u(rng) < 0.95;
      g.set(x, y, in);
    }
  }
  return g;
}

inline void expect_same_cells(const RunGrid& runs, const CellGrid& cells) {
  ASSERT_EQ(runs.width, cells.width);
  ASSERT_EQ(runs.height, cells.height);
  for (int y = 0; y < cells.height; ++y) {
    for (int x = 0; x < cells.width; ++x) ASSERT_EQ(runs.in(x, y), cells.in(x, y)) << x << "," << y;
  }
  // The runs are sorted, disjoint and apart.
  for (int y = 0; y < runs.height; ++y) {
    const auto row = runs.row(y);
    for (std::size_t i = 0; i < row.size(); ++i) {
      ASSERT_LT(row[i].begin, row[i].end);
      if (i > 0) {
        ASSERT_LT(row[i - 1].end, row[i].begin);
      }
    }
  }
}

}  // namespace morphox::trace
