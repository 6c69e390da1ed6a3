#include "renderer/trace/cell_grid.h"

#include <gtest/gtest.h>

#include <random>

namespace morphox::trace {
namespace {

CellGrid grid_from(const std::vector<std::string>& rows) {
  CellGrid g(int(rows[0].size()), int(rows.size()));
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) g.set(x, y, rows[y][x] == '#');
  }
  return g;
}

TEST(CellGrid, DistanceTransformMatchesBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + int(rng() % 23), h = 1 + int(rng() % 19);
    CellGrid g(w, h);
    for (auto& c : g.cells) c = rng() % 13 == 0;
    const std::vector<std::int64_t> d = squared_distance_transform(g);
    bool any = false;
    for (auto c : g.cells) any |= c != 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        std::int64_t best = std::numeric_limits<std::int64_t>::max();
        for (int j = 0; j < h; ++j) {
          for (int i = 0; i < w; ++i) {
            if (g.in(i, j))
              best = std::min<std::int64_t>(best, (x - i) * (x - i) + (y - j) * (y - j));
          }
        }
        if (any) {
          ASSERT_EQ(d[g.index(x, y)], best) << trial << ": " << x << "," << y;
        } else {
          ASSERT_GT(d[g.index(x, y)], std::int64_t(w) * w + std::int64_t(h) * h);
        }
      }
    }
  }
}

TEST(CellGrid, ComponentsAreFourConnectedInScanOrder) {
  const CellGrid g = grid_from({"#..#", "#.#.", "..#."});
  int count = 0;
  const std::vector<int> labels = label_components(g, count);
  EXPECT_EQ(count, 3);  // the diagonal contact of (3,0) and (2,1) does not join them
  EXPECT_EQ(labels[g.index(0, 0)], 0);
  EXPECT_EQ(labels[g.index(0, 1)], 0);
  EXPECT_EQ(labels[g.index(3, 0)], 1);
  EXPECT_EQ(labels[g.index(2, 2)], 2);
  EXPECT_EQ(labels[g.index(1, 1)], -1);
}

TEST(CellGrid, FillHolesFillsOnlyEnclosedCells) {
  CellGrid g = grid_from({".....", ".###.", ".#.#.", ".###.", "....."});
  fill_holes(g);
  EXPECT_TRUE(g.in(2, 2));
  EXPECT_FALSE(g.in(0, 0));
  CellGrid open = grid_from({".....", ".###.", ".#...", ".###.", "....."});
  fill_holes(open);
  EXPECT_FALSE(open.in(2, 2));
}

TEST(CellGrid, PinchesAreBrokenWithoutTouchingKeptCells) {
  CellGrid g = grid_from({"##..", "##..", "..##", "..##"});
  CellGrid keep = grid_from({"#...", "....", "....", "...#"});
  ASSERT_TRUE(remove_pinches(g, keep));
  EXPECT_TRUE(g.in(0, 0));
  EXPECT_TRUE(g.in(3, 3));
  for (int y = 0; y + 1 < g.height; ++y) {
    for (int x = 0; x + 1 < g.width; ++x) {
      const bool a = g.in(x, y), b = g.in(x + 1, y), c = g.in(x, y + 1), d = g.in(x + 1, y + 1);
      EXPECT_FALSE((a && d && !b && !c) || (b && c && !a && !d)) << x << "," << y;
    }
  }
  CellGrid both = grid_from({"#.", ".#"});
  EXPECT_FALSE(remove_pinches(both, both));
}

TEST(CellGrid, BoundaryIsClockwiseFromTheTopLeftWithoutCollinearCorners) {
  const CellGrid square = grid_from({"....", ".##.", ".##.", "...."});
  using C = std::array<std::int64_t, 2>;
  EXPECT_EQ(trace_boundary(square), (std::vector<C>{{1, 1}, {3, 1}, {3, 3}, {1, 3}}));
  const CellGrid ell = grid_from({"#..", "#..", "###"});
  EXPECT_EQ(trace_boundary(ell), (std::vector<C>{{0, 0}, {1, 0}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}));
}

}  // namespace
}  // namespace morphox::trace
