#include "renderer/raster/coverage_cells.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

// One segment piece inside one pixel; col = −1 collects pieces left of the canvas (their
// cover raises the winding of the whole row; they are not pixels of the canvas).
struct RawCell {
  int row;
  int col;
  double cover;  // signed height of the piece (+ downwards along the segment's direction)
  double area;   // cover × (distance from the piece's mid x to the pixel's right edge)
  std::int32_t key;
};

// Deposits the piece of a segment inside row `row` from (xa, ya) to (xb, yb) (ya ≤ yb, both in
// [row, row + 1]); `sign` is +1 if the segment runs downwards.
void add_row_piece(int row, double xa, double xb, double height, double sign, std::int32_t key,
                   int width, std::vector<RawCell>& out) {
  const double dy = sign * height;
  const double lo = std::min(xa, xb), hi = std::max(xa, xb), span = hi - lo;
  // The fraction of the piece's height over the x interval [u, v] ⊂ [lo, hi].
  auto part = [&](double u, double v) { return span > 0.0 ? dy * (v - u) / span : dy; };
  if (lo < 0.0) {
    const double cut = std::min(hi, 0.0);
    const double left = span > 0.0 ? part(lo, cut) : dy;
    out.push_back({row, -1, left, 0.0, key});
    if (hi <= 0.0) return;
  }
  const double start = std::max(lo, 0.0);
  if (start >= double(width)) return;
  const double end = std::min(hi, double(width));
  const int c0 = int(std::floor(start));
  const int c1 = std::min(width - 1, int(std::floor(end)));
  for (int c = c0; c <= c1; ++c) {
    const double u = std::max(start, double(c)), v = std::min(end, double(c + 1));
    if (v < u) continue;
    const double piece = span > 0.0 ? part(u, v) : (c == c0 ? dy : 0.0);
    out.push_back({row, c, piece, piece * (double(c + 1) - 0.5 * (u + v)), key});
  }
}

void add_segment(const BoundarySegment& s, int width, int row_begin, int row_end,
                 std::vector<RawCell>& out) {
  const double x0 = s.from.x, y0 = s.from.y, x1 = s.to.x, y1 = s.to.y;
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return;
  if (y0 == y1) {
    // Horizontal: no change of winding, but the pixels it runs through are boundary pixels.
    const double r = std::floor(y0);
    if (r < row_begin || r >= row_end) return;
    add_row_piece(int(r), x0, x1, 0.0, 1.0, s.key, width, out);
    return;
  }
  const double sign = y1 > y0 ? 1.0 : -1.0;
  const double ylo = std::max(std::min(y0, y1), double(row_begin));
  const double yhi = std::min(std::max(y0, y1), double(row_end));
  if (ylo > yhi) return;
  const double slope = (x1 - x0) / (y1 - y0);
  const int r0 = int(std::floor(ylo));
  const int r1 = std::min(row_end - 1, int(std::floor(yhi)));
  for (int r = r0; r <= r1; ++r) {
    const double ya = std::max(ylo, double(r)), yb = std::min(yhi, double(r + 1));
    if (yb < ya) continue;
    const double xa = x0 + (ya - y0) * slope, xb = x0 + (yb - y0) * slope;
    add_row_piece(r, xa, xb, yb - ya, sign, s.key, width, out);
  }
}

}  // namespace

std::vector<CoverageCell> coverage_cells(std::span<const BoundarySegment> segments,
                                         std::span<const std::uint32_t> indices, int width,
                                         int row_begin, int row_end) {
  std::vector<RawCell> raw;
  for (std::uint32_t i : indices) add_segment(segments[i], width, row_begin, row_end, raw);
  // A stable order for the sums, whatever the input order of equal cells: (row, col, key).
  std::sort(raw.begin(), raw.end(), [](const RawCell& a, const RawCell& b) {
    if (a.row != b.row) return a.row < b.row;
    if (a.col != b.col) return a.col < b.col;
    if (a.key != b.key) return a.key < b.key;
    if (a.cover != b.cover) return a.cover < b.cover;
    return a.area < b.area;
  });
  std::vector<CoverageCell> cells;
  std::size_t i = 0;
  while (i < raw.size()) {
    const int row = raw[i].row;
    double carry = 0.0;  // winding just left of the current pixel
    while (i < raw.size() && raw[i].row == row) {
      const int col = raw[i].col;
      double cover = 0.0, area = 0.0;
      std::int32_t key = raw[i].key;
      for (; i < raw.size() && raw[i].row == row && raw[i].col == col; ++i) {
        cover += raw[i].cover;
        area += raw[i].area;
        key = std::min(key, raw[i].key);
      }
      if (col >= 0) {
        const double c = std::min(1.0, std::abs(carry + area));
        cells.push_back({col, row, float(c), key});
      }
      carry += cover;
    }
  }
  return cells;
}

}  // namespace morphox
