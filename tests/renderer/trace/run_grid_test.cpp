#include "renderer/trace/run_grid.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tests/renderer/trace/run_grid_support.h"

namespace morphox::trace {
namespace {

TEST(RunGrid, ConvertsBothWays) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const CellGrid g = random_grid(rng, 17 + trial, 13 + trial % 5);
    const RunGrid r = to_runs(g);
    expect_same_cells(r, g);
    EXPECT_EQ(to_cells(r).cells, g.cells);
  }
}

// Each operation gives the dense one's cells (cell_grid.h is the reference).
TEST(RunGrid, OperationsMatchTheDenseOnes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    const CellGrid g = random_grid(rng, 12 + trial % 23, 10 + trial % 17);
    const RunGrid r = to_runs(g);

    int dense_count = 0, run_count = 0;
    const std::vector<int> dense_labels = label_components(g, dense_count);
    const std::vector<int> run_labels = label_runs(r, run_count);
    ASSERT_EQ(run_count, dense_count);
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const std::ptrdiff_t at = r.run_at(x, y);
        ASSERT_EQ(at >= 0, g.in(x, y));
        if (at >= 0) {
          ASSERT_EQ(run_labels[std::size_t(at)], dense_labels[g.index(x, y)]);
        }
      }
    }

    CellGrid filled = g;
    fill_holes(filled);
    expect_same_cells(fill_holes(r), filled);

    // Pinches against a random set of kept cells, cleared in the same order.
    CellGrid keep(g.width, g.height);
    for (std::size_t i = 0; i < keep.cells.size(); ++i)
      keep.cells[i] = g.cells[i] && rng() % 4 == 0;
    CellGrid pinched = g;
    RunGrid run_pinched = r;
    const bool dense_ok = remove_pinches(pinched, keep);
    ASSERT_EQ(remove_pinches(run_pinched, to_runs(keep)), dense_ok);
    if (dense_ok) expect_same_cells(run_pinched, pinched);

    // The component of the first in cell, and its boundary once filled and pinch-free.
    if (!r.empty()) {
      int y = 0;
      while (r.row(y).empty()) ++y;
      const int x = r.row(y).front().begin;
      CellGrid one = g;
      keep_component_of(one, x, y);
      expect_same_cells(component_of(r, x, y), one);
      CellGrid simple = one;
      fill_holes(simple);
      if (remove_pinches(simple, CellGrid(g.width, g.height))) {
        CellGrid only = simple;
        keep_component_of(only, x, y);
        EXPECT_EQ(trace_boundary(to_runs(only)), trace_boundary(only));
      }
    }

    for (const int lattice : {2, 4}) {
      CellGrid whole(g.width / lattice, g.height / lattice), touched = whole;
      for (int by = 0; by < whole.height; ++by) {
        for (int bx = 0; bx < whole.width; ++bx) {
          bool all = true, any = false;
          for (int j = 0; j < lattice; ++j) {
            for (int i = 0; i < lattice; ++i) {
              all = all && g.in(bx * lattice + i, by * lattice + j);
              any = any || g.in(bx * lattice + i, by * lattice + j);
            }
          }
          whole.set(bx, by, all);
          touched.set(bx, by, any);
        }
      }
      expect_same_cells(whole_blocks(r, lattice), whole);
      expect_same_cells(touched_blocks(r, lattice), touched);
      EXPECT_TRUE(contains(touched_blocks(r, lattice), whole_blocks(r, lattice)));
      const RunGrid cells = block_cells(whole_blocks(r, lattice), lattice, g.width, g.height);
      for (int y = 0; y < g.height; ++y) {
        for (int x = 0; x < g.width; ++x) {
          ASSERT_EQ(cells.in(x, y), whole.in(x / lattice, y / lattice));
        }
      }
    }
  }
}

TEST(RunGrid, UniteAndNormalise) {
  const RunGrid a = to_runs(CellGrid(6, 1));  // empty
  RunGrid b = RunGrid::building(6, 1);
  const std::vector<trace::Run> runs{{0, 2}, {3, 4}};
  b.append_row(runs);
  b.finish();
  EXPECT_EQ(unite(a, b), b);
  std::vector<trace::Run> messy{{4, 9}, {-2, 1}, {1, 2}, {3, 4}};
  normalise_runs(messy, 6);
  EXPECT_EQ(messy, (std::vector<trace::Run>{{0, 2}, {3, 6}}));
}

}  // namespace
}  // namespace morphox::trace
