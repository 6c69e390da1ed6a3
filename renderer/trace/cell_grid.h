#pragma once
/// Internal to renderer/trace: a grid of square cells, the raster the tracer works on. Cell
/// (x, y) covers [x, x + 1] × [y, y + 1] in grid units (y down, like pixel space).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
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

/// The cell remove_pinches clears for the 2×2 block whose top-left cell is (x, y): nothing if the
/// block is no pinch, else the first of its two in cells (top row first) that `keep` does not
/// mark, or {−1, −1} if it marks both.
template <typename In, typename Keep>
std::optional<std::array<int, 2>> pinch_cell(const In& in, const Keep& keep, int x, int y) {
  const bool a = in(x, y), b = in(x + 1, y), c = in(x, y + 1), d = in(x + 1, y + 1);
  std::array<int, 2> cell, other;
  if (a && d && !b && !c) {
    cell = {x, y}, other = {x + 1, y + 1};
  } else if (b && c && !a && !d) {
    cell = {x + 1, y}, other = {x, y + 1};
  } else {
    return std::nullopt;
  }
  if (keep(cell[0], cell[1])) std::swap(cell, other);
  if (keep(cell[0], cell[1])) return std::array<int, 2>{-1, -1};
  return cell;
}

/// Keeps only the 4-connected component of `grid` containing cell (x, y), which must be in.
void keep_component_of(CellGrid& grid, int x, int y);

/// The direction the clockwise boundary walk leaves lattice corner (x, y) in, for cells that
/// are in where in(x, y): 0 right along a top side, 1 down along a right side, 2 left along a
/// bottom side, 3 up along a left side (the first that applies). Throws if the corner is on no
/// boundary edge.
template <typename In>
int boundary_direction(const In& in, int x, int y) {
  if (in(x, y) && !in(x, y - 1)) return 0;
  if (in(x - 1, y) && !in(x, y)) return 1;
  if (in(x - 1, y - 1) && !in(x - 1, y)) return 2;
  if (in(x, y - 1) && !in(x - 1, y - 1)) return 3;
  throw std::logic_error("trace_boundary: lattice corner on no boundary edge");
}

/// The boundary of the in cells as lattice corners in grid units, clockwise on screen (y
/// down), starting at the top-left corner of the first in cell in row-major order, with
/// collinear corners dropped. Requires one 4-connected component without holes or pinches.
std::vector<std::array<std::int64_t, 2>> trace_boundary(const CellGrid& grid);

}  // namespace morphox::trace
