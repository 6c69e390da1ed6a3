// Cell-grid operations of the tracer: distance transform, components, holes, pinches and the
// boundary walk. Everything is integer and serial, so the result is the same on any machine.

#include "renderer/trace/cell_grid.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace morphox::trace {
namespace {

constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// Breadth-first flood over cells for which `member(x, y)` holds, from `seeds`, marking `seen`.
template <typename Member>
void flood(const CellGrid& grid, std::vector<std::size_t> queue, std::vector<std::uint8_t>& seen,
           Member member) {
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int x = int(queue[head] % grid.width);
    const int y = int(queue[head] / grid.width);
    for (const auto& s : kSteps) {
      const int nx = x + s[0];
      const int ny = y + s[1];
      if (!grid.inside(nx, ny) || !member(nx, ny)) continue;
      const std::size_t n = grid.index(nx, ny);
      if (seen[n]) continue;
      seen[n] = 1;
      queue.push_back(n);
    }
  }
}

}  // namespace

std::vector<std::int64_t> squared_distance_transform(const CellGrid& sources) {
  const int w = sources.width;
  const int h = sources.height;
  const std::int64_t far = std::int64_t(w) + h + 1;
  // Phase 1: per column, the distance to the nearest source in that column.
  std::vector<std::int64_t> g(std::size_t(w) * h);
  for (int x = 0; x < w; ++x) {
    g[x] = sources.in(x, 0) ? 0 : far;
    for (int y = 1; y < h; ++y) {
      g[sources.index(x, y)] = sources.in(x, y) ? 0 : std::min(far, g[sources.index(x, y - 1)] + 1);
    }
    for (int y = h - 2; y >= 0; --y) {
      const std::int64_t below = g[sources.index(x, y + 1)] + 1;
      if (below < g[sources.index(x, y)]) g[sources.index(x, y)] = below;
    }
  }
  // Phase 2: per row, the lower envelope of the parabolas (x − i)² + g(i)².
  std::vector<std::int64_t> result(std::size_t(w) * h);
  std::vector<int> s(w), t(w);
  for (int y = 0; y < h; ++y) {
    const std::int64_t* row = g.data() + std::size_t(y) * w;
    auto f = [&](std::int64_t x, int i) { return (x - i) * (x - i) + row[i] * row[i]; };
    auto sep = [&](int i, int u) {
      return (std::int64_t(u) * u - std::int64_t(i) * i + row[u] * row[u] - row[i] * row[i]) /
             (2 * std::int64_t(u - i));
    };
    int q = 0;
    s[0] = 0;
    t[0] = 0;
    for (int u = 1; u < w; ++u) {
      while (q >= 0 && f(t[q], s[q]) > f(t[q], u)) --q;
      if (q < 0) {
        q = 0;
        s[0] = u;
      } else {
        const std::int64_t wx = 1 + sep(s[q], u);
        if (wx < w) {
          ++q;
          s[q] = u;
          t[q] = int(wx);
        }
      }
    }
    for (int u = w - 1; u >= 0; --u) {
      result[std::size_t(y) * w + u] = f(u, s[q]);
      if (u == t[q]) --q;
    }
  }
  return result;
}

std::vector<int> label_components(const CellGrid& grid, int& count) {
  std::vector<int> labels(grid.cells.size(), -1);
  count = 0;
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    if (!grid.cells[i] || labels[i] >= 0) continue;
    queue.assign(1, i);
    labels[i] = count;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int x = int(queue[head] % grid.width);
      const int y = int(queue[head] / grid.width);
      for (const auto& st : kSteps) {
        const int nx = x + st[0];
        const int ny = y + st[1];
        if (!grid.in(nx, ny)) continue;
        const std::size_t n = grid.index(nx, ny);
        if (labels[n] >= 0) continue;
        labels[n] = count;
        queue.push_back(n);
      }
    }
    ++count;
  }
  return labels;
}

void fill_holes(CellGrid& grid) {
  std::vector<std::uint8_t> outside(grid.cells.size(), 0);
  std::vector<std::size_t> seeds;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const bool border = x == 0 || y == 0 || x == grid.width - 1 || y == grid.height - 1;
      if (border && !grid.in(x, y)) {
        outside[grid.index(x, y)] = 1;
        seeds.push_back(grid.index(x, y));
      }
    }
  }
  flood(grid, std::move(seeds), outside, [&](int x, int y) { return !grid.in(x, y); });
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    if (!outside[i]) grid.cells[i] = 1;
  }
}

bool remove_pinches(CellGrid& grid, const CellGrid& keep) {
  // Clearing a cell can only create pinches next to it, so a few sweeps settle.
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y + 1 < grid.height; ++y) {
      for (int x = 0; x + 1 < grid.width; ++x) {
        const auto cell = pinch_cell([&](int cx, int cy) { return grid.in(cx, cy); },
                                     [&](int cx, int cy) { return keep.in(cx, cy); }, x, y);
        if (!cell) continue;
        if ((*cell)[0] < 0) return false;
        grid.set((*cell)[0], (*cell)[1], false);
        changed = true;
      }
    }
  }
  return true;
}

void keep_component_of(CellGrid& grid, int x, int y) {
  std::vector<std::uint8_t> seen(grid.cells.size(), 0);
  seen[grid.index(x, y)] = 1;
  flood(grid, {grid.index(x, y)}, seen, [&](int cx, int cy) { return grid.in(cx, cy); });
  for (std::size_t i = 0; i < grid.cells.size(); ++i) grid.cells[i] = seen[i];
}

std::vector<std::array<std::int64_t, 2>> trace_boundary(const CellGrid& grid) {
  const auto first =
      std::find_if(grid.cells.begin(), grid.cells.end(), [](std::uint8_t c) { return c != 0; });
  if (first == grid.cells.end()) return {};
  const std::size_t start_cell = std::size_t(first - grid.cells.begin());
  const int sx = int(start_cell % grid.width);
  const int sy = int(start_cell / grid.width);
  // Directed boundary edges keep the in cells on their right on screen (clockwise walk).
  auto in = [&](int cx, int cy) { return grid.in(cx, cy); };
  constexpr int kMove[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::vector<std::array<std::int64_t, 2>> corners;
  int x = sx, y = sy;
  int direction = 0;
  const std::size_t limit = 4 * grid.cells.size() + 4;
  for (std::size_t steps = 0; steps < limit; ++steps) {
    const int d = boundary_direction(in, x, y);
    if (steps == 0 || d != direction) corners.push_back({x, y});
    direction = d;
    x += kMove[d][0];
    y += kMove[d][1];
    if (x == sx && y == sy) return corners;
  }
  throw std::logic_error("trace_boundary: the boundary walk did not close");
}

}  // namespace morphox::trace
