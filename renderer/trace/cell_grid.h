#pragma once
/// Internal to renderer/trace: a grid of square cells, the raster the tracer works on. Cell
/// (x, y) covers [x, x + 1] × [y, y + 1] in grid units (y down, like pixel space).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace morphox::trace {

/// One byte per cell, row-major; 0 = out, anything else = in.
struct CellGrid {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> cells;

  CellGrid() = default;
  CellGrid(int w, int h) : width(w), height(h), cells(std::size_t(w) * std::size_t(h), 0) {}

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// False outside the grid.
  bool in(int x, int y) const { return inside(x, y) && cells[index(x, y)] != 0; }
  void set(int x, int y, bool value) { cells[index(x, y)] = value ? 1 : 0; }
};

/// Exact squared Euclidean distance, in cells, from every cell centre to the nearest centre of
/// a cell that is in `sources` (Meijster, Roerdink and Hesselink 2000, integer arithmetic, so
/// the same on every machine). A grid without sources gives a huge value everywhere.
std::vector<std::int64_t> squared_distance_transform(const CellGrid& sources);

/// The 4-connected components of the in cells: a label per cell (−1 for out cells), labels
/// numbered 0… in the order of each component's first cell in row-major order.
std::vector<int> label_components(const CellGrid& grid, int& count);

/// Sets every out cell not 4-connected to the grid's border through out cells (the holes).
void fill_holes(CellGrid& grid);

/// Removes diagonal-only contacts ("pinches": in cells meeting at one corner while both other
/// cells of that 2×2 block are out) by clearing one in cell of each, never one that `keep`
/// marks; repeated until none is left, so the boundary of each component is a simple closed
/// curve. Returns false if a pinch could only be broken by clearing a kept cell.
bool remove_pinches(CellGrid& grid, const CellGrid& keep);

/// Keeps only the 4-connected component of `grid` containing cell (x, y), which must be in.
void keep_component_of(CellGrid& grid, int x, int y);

/// The boundary of the in cells as lattice corners in grid units, clockwise on screen (y
/// down), starting at the top-left corner of the first in cell in row-major order, with
/// collinear corners dropped. Requires one 4-connected component without holes or pinches.
std::vector<std::array<std::int64_t, 2>> trace_boundary(const CellGrid& grid);

}  // namespace morphox::trace
