// Run-length regions of the tracer (run_grid.h): each operation is the dense one of
// cell_grid.cpp restated on runs. Everything is integer and serial: the same cells on any
// machine.

#include "renderer/trace/run_grid.h"

#include <algorithm>
#include <numeric>
#include <span>
#include <stdexcept>
#include <tuple>

namespace morphox::trace {
namespace {

// Union-find over run indices, roots the smallest index of their set (so a component's root
// is its first run in row-major order).
class RunSets {
 public:
  explicit RunSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::uint32_t root(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = root(a), b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Joins the runs of consecutive rows that share a column (4-connectivity).
template <typename Rows>
void join_rows(const Rows& rows, int height, RunSets& sets) {
  for (int y = 1; y < height; ++y) {
    const auto above = rows.row(y - 1), here = rows.row(y);
    const std::size_t a0 = rows.first_run(y - 1), h0 = rows.first_run(y);
    std::size_t i = 0, j = 0;
    while (i < above.size() && j < here.size()) {
      if (above[i].begin < here[j].end && here[j].begin < above[i].end) {
        sets.join(std::uint32_t(a0 + i), std::uint32_t(h0 + j));
      }
      if (above[i].end < here[j].end) {
        ++i;
      } else {
        ++j;
      }
    }
  }
}

// The cells in both sorted run lists, appended to `out`.
void intersect_runs(std::span<const Run> a, std::span<const Run> b, std::vector<Run>& out) {
  std::size_t i = 0, k = 0;
  while (i < a.size() && k < b.size()) {
    const int begin = std::max(a[i].begin, b[k].begin), end = std::min(a[i].end, b[k].end);
    if (begin < end) out.push_back({begin, end});
    if (a[i].end < b[k].end) {
      ++i;
    } else {
      ++k;
    }
  }
}

// The out cells of each row as runs (the complement within [0, width)).
RunGrid complement(const RunGrid& grid) {
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> gaps;
  for (int y = 0; y < grid.height; ++y) {
    gaps.clear();
    int x = 0;
    for (const Run& r : grid.row(y)) {
      if (r.begin > x) gaps.push_back({x, r.begin});
      x = r.end;
    }
    if (x < grid.width) gaps.push_back({x, grid.width});
    out.append_row(gaps);
  }
  out.finish();
  return out;
}

// The grid's rows as vectors, for the few operations that change single cells.
struct MutableRows {
  int width = 0;
  std::vector<std::vector<Run>> rows;

  explicit MutableRows(const RunGrid& grid) : width(grid.width), rows(std::size_t(grid.height)) {
    for (int y = 0; y < grid.height; ++y) {
      rows[std::size_t(y)].assign(grid.row(y).begin(), grid.row(y).end());
    }
  }
  bool in(int x, int y) const {
    if (y < 0 || y >= int(rows.size()) || x < 0 || x >= width) return false;
    const auto& r = rows[std::size_t(y)];
    const auto it = run_ending_after(r.begin(), r.end(), x);
    return it != r.end() && it->begin <= x;
  }
  void clear(int x, int y) {
    auto& r = rows[std::size_t(y)];
    const auto it = run_ending_after(r.begin(), r.end(), x);
    const Run run = *it;
    const std::ptrdiff_t at = it - r.begin();
    r.erase(it);
    if (x + 1 < run.end) r.insert(r.begin() + at, {x + 1, run.end});
    if (run.begin < x) r.insert(r.begin() + at, {run.begin, x});
  }
  // The smallest t ≥ from where row y changes between cells t and t + 1, or −1.
  int next_transition(int y, int from) const {
    const auto& r = rows[std::size_t(y)];
    auto it = run_ending_after(r.begin(), r.end(), from);
    for (; it != r.end(); ++it) {
      if (it->begin > 0 && it->begin - 1 >= from) return it->begin - 1;
      if (it->end < width) return it->end - 1;
    }
    return -1;
  }
  RunGrid grid(int height) const {
    RunGrid g = RunGrid::building(width, height);
    for (const auto& r : rows) g.append_row(r);
    g.finish();
    return g;
  }
};

}  // namespace

RunGrid::RunGrid(int w, int h) : width(w), height(h), starts_(std::size_t(h) + 1, 0) {}

bool RunGrid::in(int x, int y) const {
  return run_at(x, y) >= 0;
}

std::ptrdiff_t RunGrid::run_at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return -1;
  const auto r = row(y);
  const auto it = run_ending_after(r.begin(), r.end(), x);
  if (it == r.end() || it->begin > x) return -1;
  return std::ptrdiff_t(starts_[std::size_t(y)]) + (it - r.begin());
}

void RunGrid::append_row(std::span<const Run> runs) {
  runs_.insert(runs_.end(), runs.begin(), runs.end());
  starts_.push_back(std::uint32_t(runs_.size()));
}

void RunGrid::finish() {
  while (starts_.size() < std::size_t(height) + 1) starts_.push_back(std::uint32_t(runs_.size()));
}

void normalise_runs(std::vector<Run>& runs, int width) {
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.begin < b.begin; });
  std::size_t out = 0;
  for (const Run& r : runs) {
    const Run c{std::max(r.begin, 0), std::min(r.end, width)};
    if (c.begin >= c.end) continue;
    if (out > 0 && c.begin <= runs[out - 1].end) {
      runs[out - 1].end = std::max(runs[out - 1].end, c.end);
    } else {
      runs[out++] = c;
    }
  }
  runs.resize(out);
}

RunGrid unite(const RunGrid& a, const RunGrid& b) {
  RunGrid out = RunGrid::building(a.width, a.height);
  std::vector<Run> runs;
  for (int y = 0; y < a.height; ++y) {
    runs.assign(a.row(y).begin(), a.row(y).end());
    runs.insert(runs.end(), b.row(y).begin(), b.row(y).end());
    normalise_runs(runs, a.width);
    out.append_row(runs);
  }
  out.finish();
  return out;
}

std::vector<int> label_runs(const RunGrid& grid, int& count) {
  RunSets sets(grid.run_count());
  join_rows(grid, grid.height, sets);
  std::vector<int> labels(grid.run_count(), -1);
  count = 0;
  for (std::uint32_t i = 0; i < labels.size(); ++i) {
    const std::uint32_t r = sets.root(i);
    labels[i] = r == i ? count++ : labels[r];
  }
  return labels;
}

RunGrid fill_holes(const RunGrid& grid) {
  const RunGrid gaps = complement(grid);
  RunSets sets(gaps.run_count());
  join_rows(gaps, gaps.height, sets);
  std::vector<std::uint8_t> outside(gaps.run_count(), 0);
  for (int y = 0; y < gaps.height; ++y) {
    const auto row = gaps.row(y);
    for (std::size_t i = 0; i < row.size(); ++i) {
      const bool border =
          y == 0 || y == gaps.height - 1 || row[i].begin == 0 || row[i].end == gaps.width;
      if (border) outside[sets.root(std::uint32_t(gaps.first_run(y) + i))] = 1;
    }
  }
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> runs;
  for (int y = 0; y < gaps.height; ++y) {
    runs.clear();
    int x = 0;
    const auto row = gaps.row(y);
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!outside[sets.root(std::uint32_t(gaps.first_run(y) + i))]) continue;
      if (row[i].begin > x) runs.push_back({x, row[i].begin});
      x = row[i].end;
    }
    if (x < grid.width) runs.push_back({x, grid.width});
    out.append_row(runs);
  }
  out.finish();
  return out;
}

bool remove_pinches(RunGrid& grid, const RunGrid& keep) {
  // A pinch at block (x, y) needs both rows to change between x and x + 1, so only those
  // columns are visited, in the dense sweep's order and against the current cells.
  MutableRows rows(grid);
  bool any = false;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y + 1 < grid.height; ++y) {
      for (int from = 0;;) {
        int t0 = rows.next_transition(y, from), t1 = rows.next_transition(y + 1, from);
        while (t0 >= 0 && t1 >= 0 && t0 != t1) {
          from = std::max(t0, t1);
          t0 = rows.next_transition(y, from);
          t1 = rows.next_transition(y + 1, from);
        }
        if (t0 < 0 || t1 < 0) break;
        const int x = t0;
        from = x + 1;
        const auto cell = pinch_cell([&](int cx, int cy) { return rows.in(cx, cy); },
                                     [&](int cx, int cy) { return keep.in(cx, cy); }, x, y);
        if (!cell) continue;
        if ((*cell)[0] < 0) return false;
        rows.clear((*cell)[0], (*cell)[1]);
        changed = any = true;
      }
    }
  }
  if (any) grid = rows.grid(grid.height);
  return true;
}

RunGrid component_of(const RunGrid& grid, int x, int y) {
  int count = 0;
  const std::vector<int> labels = label_runs(grid, count);
  const std::ptrdiff_t at = grid.run_at(x, y);
  if (at < 0) throw std::logic_error("component_of: the cell is not in");
  const int keep = labels[std::size_t(at)];
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> runs;
  for (int row = 0; row < grid.height; ++row) {
    runs.clear();
    const auto r = grid.row(row);
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (labels[grid.first_run(row) + i] == keep) runs.push_back(r[i]);
    }
    out.append_row(runs);
  }
  out.finish();
  return out;
}

std::vector<std::array<std::int64_t, 2>> trace_boundary(const RunGrid& grid) {
  int sy = 0;
  while (sy < grid.height && grid.row(sy).empty()) ++sy;
  if (sy == grid.height) return {};
  const int sx = grid.row(sy).front().begin;
  // The first run of row y ending after x (−1: none), or beginning after x.
  auto run_from = [&](int x, int y) -> const Run* {
    if (y < 0 || y >= grid.height) return nullptr;
    const auto r = grid.row(y);
    const auto it = run_ending_after(r.begin(), r.end(), x);
    return it == r.end() ? nullptr : &*it;
  };
  auto in = [&](int cx, int cy) { return grid.in(cx, cy); };
  std::vector<std::array<std::int64_t, 2>> corners;
  int x = sx, y = sy;
  int direction = 0;
  const std::size_t limit = 4 * grid.run_count() + 4 * std::size_t(grid.height) + 8;
  for (std::size_t steps = 0; steps < limit; ++steps) {
    const int d = boundary_direction(in, x, y);
    if (steps == 0 || d != direction) corners.push_back({x, y});
    direction = d;
    // A side runs on while the cells on its two sides stay as they are: along a top side to
    // the end of the run below it or the start of the next run above it; along a bottom side
    // back to the start of the run above it or the end of the last run below it.
    if (d == 0) {
      int end = run_from(x, y)->end;
      if (const Run* above = run_from(x, y - 1)) end = std::min(end, above->begin);
      x = end;
    } else if (d == 2) {
      const auto above = grid.row(y - 1);
      const auto it = run_ending_after(above.begin(), above.end(), x - 1);
      int begin = it->begin;
      if (y < grid.height) {
        const auto below = grid.row(y);
        const auto b = run_ending_after(below.begin(), below.end(), x - 1);
        if (b != below.begin()) begin = std::max(begin, std::prev(b)->end);
      }
      x = begin;
    } else {
      y += d == 1 ? 1 : -1;
    }
    if (x == sx && y == sy) return corners;
  }
  throw std::logic_error("trace_boundary: the boundary walk did not close");
}

RunGrid whole_blocks(const RunGrid& grid, int lattice) {
  const int bw = grid.width / lattice, bh = grid.height / lattice;
  RunGrid out = RunGrid::building(bw, bh);
  std::vector<Run> common, next, blocks;
  for (int by = 0; by < bh; ++by) {
    common.assign(grid.row(by * lattice).begin(), grid.row(by * lattice).end());
    for (int j = 1; j < lattice; ++j) {
      next.clear();
      intersect_runs(common, grid.row(by * lattice + j), next);
      common.swap(next);
    }
    blocks.clear();
    for (const Run& c : common) {
      const int b = (c.begin + lattice - 1) / lattice, e = std::min(bw, c.end / lattice);
      if (b < e) blocks.push_back({b, e});
    }
    normalise_runs(blocks, bw);
    out.append_row(blocks);
  }
  out.finish();
  return out;
}

RunGrid touched_blocks(const RunGrid& grid, int lattice) {
  const int bw = grid.width / lattice, bh = grid.height / lattice;
  RunGrid out = RunGrid::building(bw, bh);
  std::vector<Run> blocks;
  for (int by = 0; by < bh; ++by) {
    blocks.clear();
    for (int j = 0; j < lattice; ++j) {
      for (const Run& c : grid.row(by * lattice + j)) {
        blocks.push_back({c.begin / lattice, (c.end + lattice - 1) / lattice});
      }
    }
    normalise_runs(blocks, bw);
    out.append_row(blocks);
  }
  out.finish();
  return out;
}

RunGrid block_cells(const RunGrid& blocks, int lattice, int width, int height) {
  RunGrid out = RunGrid::building(width, height);
  std::vector<Run> cells;
  for (int y = 0; y < height; ++y) {
    cells.clear();
    if (y / lattice < blocks.height) {
      for (const Run& b : blocks.row(y / lattice)) {
        cells.push_back({b.begin * lattice, std::min(width, b.end * lattice)});
      }
    }
    out.append_row(cells);
  }
  out.finish();
  return out;
}

RunGrid rim_of(const RunGrid& grid) {
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> covered, rim;
  for (int y = 0; y < grid.height; ++y) {
    // The cells whose neighbours above and below are both in.
    covered.clear();
    if (y > 0 && y + 1 < grid.height) intersect_runs(grid.row(y - 1), grid.row(y + 1), covered);
    rim.clear();
    std::size_t c = 0;
    for (const Run& run : grid.row(y)) {
      // A run's cells but its ends have in cells left and right: those covered above and
      // below are not on the rim.
      int x = run.begin;
      while (c < covered.size() && covered[c].end <= run.begin) ++c;
      for (std::size_t k = c; k < covered.size() && covered[k].begin < run.end; ++k) {
        const int b = std::max(covered[k].begin, run.begin + 1);
        const int e = std::min(covered[k].end, run.end - 1);
        if (b >= e) continue;
        if (b > x) rim.push_back({x, b});
        x = e;
      }
      if (x < run.end) rim.push_back({x, run.end});
    }
    out.append_row(rim);
  }
  out.finish();
  return out;
}

bool contains(const RunGrid& outer, const RunGrid& inner) {
  for (int y = 0; y < inner.height; ++y) {
    const auto o = outer.row(y);
    for (const Run& r : inner.row(y)) {
      const auto it = run_ending_after(o.begin(), o.end(), r.begin);
      if (it == o.end() || it->begin > r.begin || it->end < r.end) return false;
    }
  }
  return true;
}

RunGrid to_runs(const CellGrid& grid) {
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> runs;
  for (int y = 0; y < grid.height; ++y) {
    runs.clear();
    for (int x = 0; x < grid.width;) {
      if (!grid.in(x, y)) {
        ++x;
        continue;
      }
      const int b = x;
      while (x < grid.width && grid.in(x, y)) ++x;
      runs.push_back({b, x});
    }
    out.append_row(runs);
  }
  out.finish();
  return out;
}

CellGrid to_cells(const RunGrid& grid) {
  CellGrid out(grid.width, grid.height);
  for (int y = 0; y < grid.height; ++y) {
    for (const Run& r : grid.row(y)) {
      for (int x = r.begin; x < r.end; ++x) out.set(x, y, true);
    }
  }
  return out;
}

}  // namespace morphox::trace
