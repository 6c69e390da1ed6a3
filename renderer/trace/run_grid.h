#pragma once
/// Internal to renderer/trace: a region of a grid of square cells stored as runs of cells per
/// row, the form the tracer's regions take (docs/tracing.md, "How"). Every operation costs in
/// proportion to the rows and runs, not to the cells: a 4096² image is 268 M cells of a
/// quarter pixel but, for a shape, some 50,000 runs. The results are those of the dense
/// CellGrid operations of cell_grid.h (the reference tests/renderer/trace/run_grid_test.cpp
/// compares them with), cell for cell.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/trace/cell_grid.h"

namespace morphox::trace {

/// Cells [begin, end) of one row.
struct Run {
  int begin = 0;
  int end = 0;
  friend bool operator==(const Run&, const Run&) = default;
};

/// A width × height grid's in cells, row by row: each row's runs sorted, disjoint and not
/// touching (two runs always have an out cell between them). Cell (x, y) covers
/// [x, x + 1] × [y, y + 1], as in CellGrid.
class RunGrid {
 public:
  int width = 0;
  int height = 0;

  RunGrid() = default;
  /// Empty: no cell in.
  RunGrid(int w, int h);

  std::span<const Run> row(int y) const {
    return {runs_.data() + starts_[std::size_t(y)], runs_.data() + starts_[std::size_t(y) + 1]};
  }
  /// False outside the grid.
  bool in(int x, int y) const;
  std::size_t run_count() const { return runs_.size(); }
  bool empty() const { return runs_.empty(); }
  /// Index of row y's first run in the grid's run order (row-major), for per-run labels.
  std::size_t first_run(int y) const { return starts_[std::size_t(y)]; }
  /// The index of the run of row y holding cell x, or −1.
  std::ptrdiff_t run_at(int x, int y) const;

  /// Building row by row: a grid of that size without rows, to which rows 0, 1, … are
  /// appended in order (runs as above); finish() completes it with empty rows.
  static RunGrid building(int w, int h) {
    RunGrid g;
    g.width = w;
    g.height = h;
    return g;
  }
  void append_row(std::span<const Run> runs);
  void finish();

  friend bool operator==(const RunGrid&, const RunGrid&) = default;

 private:
  std::vector<std::uint32_t> starts_{0};  // rows appended + 1 offsets into runs_
  std::vector<Run> runs_;
};

/// The first of the sorted runs [first, last) that ends after cell x: the run holding x, if
/// one does.
template <typename It>
It run_ending_after(It first, It last, int x) {
  return std::upper_bound(first, last, x, [](int v, const Run& run) { return v < run.end; });
}

/// Sorts `runs` by begin and merges the overlapping and touching ones, clipped to [0, width).
void normalise_runs(std::vector<Run>& runs, int width);

/// The in cells of either.
RunGrid unite(const RunGrid& a, const RunGrid& b);

/// The 4-connected components: a label per run (in run order), numbered 0… in the order of
/// each component's first cell in row-major order, as label_components numbers them.
std::vector<int> label_runs(const RunGrid& grid, int& count);

/// fill_holes: every out cell not 4-connected to the grid's border through out cells is set.
RunGrid fill_holes(const RunGrid& grid);

/// remove_pinches, the same cells cleared in the same order (row-major sweeps until none is
/// left). False if a pinch could only be broken by clearing a kept cell.
bool remove_pinches(RunGrid& grid, const RunGrid& keep);

/// keep_component_of: only the 4-connected component holding cell (x, y), which must be in.
RunGrid component_of(const RunGrid& grid, int x, int y);

/// trace_boundary: the boundary of one 4-connected component without holes or pinches as
/// lattice corners, clockwise on screen from the top-left corner of its first cell.
std::vector<std::array<std::int64_t, 2>> trace_boundary(const RunGrid& grid);

/// The lattice × lattice blocks (aligned to the grid; width / lattice × height / lattice of
/// them) whose cells are all in `grid`, and those holding any in cell of it.
RunGrid whole_blocks(const RunGrid& grid, int lattice);
RunGrid touched_blocks(const RunGrid& grid, int lattice);
/// Each block of `blocks` as its lattice × lattice cells, on a width × height grid.
RunGrid block_cells(const RunGrid& blocks, int lattice, int width, int height);
/// The in cells with a 4-neighbour that is not in (outside the grid counts as not in).
RunGrid rim_of(const RunGrid& grid);

/// Every run of `inner` lies within a run of `outer` (same size).
bool contains(const RunGrid& outer, const RunGrid& inner);

/// Conversions to and from the dense form (tests, small grids).
RunGrid to_runs(const CellGrid& grid);
CellGrid to_cells(const RunGrid& grid);

}  // namespace morphox::trace
