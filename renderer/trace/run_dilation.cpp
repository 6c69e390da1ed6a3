// dilate (run_dilation.h): the exact dilation of run-length regions, row by row from the pixel
// rows within reach. Everything is integer: the same cells on any machine and thread count.

#include "renderer/trace/run_dilation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel.h"

namespace morphox::trace {

namespace {

std::int64_t isqrt(std::int64_t v) {
  if (v <= 0) return 0;
  auto r = std::int64_t(std::sqrt(double(v)));
  while (r * r > v) --r;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

// The union of the pixel rows of each aligned block of 2^k rows, for k = 0, 1, …: level k's
// node i holds rows [i·2^k, (i + 1)·2^k).
struct RowTree {
  std::vector<RunGrid> levels;

  explicit RowTree(const RunGrid& rows) {
    levels.push_back(rows);
    std::vector<Run> runs;
    while (levels.back().height > 1) {
      const RunGrid& below = levels.back();
      RunGrid up = RunGrid::building(below.width, (below.height + 1) / 2);
      for (int i = 0; i < up.height; ++i) {
        runs.assign(below.row(2 * i).begin(), below.row(2 * i).end());
        if (2 * i + 1 < below.height) {
          runs.insert(runs.end(), below.row(2 * i + 1).begin(), below.row(2 * i + 1).end());
        }
        normalise_runs(runs, below.width);
        up.append_row(runs);
      }
      up.finish();
      levels.push_back(std::move(up));
    }
  }
};

// Sorted, disjoint runs under construction: what one output row holds so far.
class Cover {
 public:
  void clear() { runs_.clear(); }
  bool holds(Run r) const {
    const auto it = run_ending_after(runs_.begin(), runs_.end(), r.begin);
    return it != runs_.end() && it->begin <= r.begin && r.end <= it->end;
  }
  void add(Run r) {
    // The runs touching or overlapping r merge with it.
    auto first = std::lower_bound(runs_.begin(), runs_.end(), r.begin,
                                  [](const Run& run, int v) { return run.end < v; });
    auto last = first;
    while (last != runs_.end() && last->begin <= r.end) {
      r.begin = std::min(r.begin, last->begin), r.end = std::max(r.end, last->end);
      ++last;
    }
    runs_.insert(runs_.erase(first, last), r);
  }
  std::vector<Run>& runs() { return runs_; }

 private:
  std::vector<Run> runs_;
};

}  // namespace

RunGrid dilate(const RunGrid& pixels, int scale, std::int64_t threshold, int width, int height) {
  RunGrid out = RunGrid::building(width, height);
  if (threshold < 0 || pixels.height == 0) {
    out.finish();
    return out;
  }
  const std::int64_t reach = isqrt(threshold);
  // half[d]: the widest horizontal distance (cells) within the threshold at vertical distance d.
  std::vector<int> half(std::size_t(reach) + 1);
  for (std::int64_t d = 0; d <= reach; ++d) half[std::size_t(d)] = int(isqrt(threshold - d * d));
  const RowTree tree(pixels);
  // A row's cells come from the pixel rows within reach, each run widened by the half-width at
  // its row's distance. Blocks of rows are taken widest first; a block whose union, widened by
  // the half-width at its nearest row (at least what any of its rows adds), adds nothing to
  // what the row holds is skipped, others are split, down to single rows widened exactly. A
  // wide reach thus costs the rows at the edges of what the row holds, not every row within
  // reach.
  struct Node {
    std::int64_t key;       // the node's widened extent, negated: widest first
    std::int64_t distance;  // from the output row to the node's nearest cell row
    int level, index;
    bool operator>(const Node& o) const {
      return std::tie(key, distance, level, index) > std::tie(o.key, o.distance, o.level, o.index);
    }
  };
  auto node = [&](int level, int index, int y) {
    const std::int64_t top = std::int64_t(scale) * (std::int64_t(index) << level);
    const std::int64_t bottom =
        std::min<std::int64_t>(std::int64_t(scale) * ((std::int64_t(index) + 1) << level),
                               std::int64_t(scale) * pixels.height) -
        1;
    const std::int64_t d = std::max<std::int64_t>({0, top - y, y - bottom});
    const auto r = tree.levels[std::size_t(level)].row(index);
    const std::int64_t extent = r.empty() ? 0
                                          : std::int64_t(scale) * (r.back().end - r.front().begin) +
                                                2 * half[std::size_t(d)];
    return Node{-extent, d, level, index};
  };
  constexpr int kScanLevel = 3;  // blocks of up to 8 rows are widened row by row
  // Rows in blocks, in parallel: each row is computed on its own, so the cells are the same
  // for any number of threads.
  constexpr int kBlock = 64;
  const int blocks = (height + kBlock - 1) / kBlock;
  std::vector<std::vector<Run>> block_runs(static_cast<std::size_t>(blocks));
  std::vector<std::vector<std::uint32_t>> block_ends(static_cast<std::size_t>(blocks));
  parallel_for(0, std::size_t(blocks), [&](std::size_t b) {
    std::vector<Node> heap;
    Cover cover;
    const int y_end = std::min(height, int(b + 1) * kBlock);
    for (int y = int(b) * kBlock; y < y_end; ++y) {
      cover.clear();
      heap.clear();
      // Pixel rows q whose cells [scale·q, scale·q + scale) lie within `reach` rows of y, as
      // the tree's nodes covering them.
      const std::int64_t lo = y - (scale - 1) - reach, hi = y + reach;
      int q0 = int(std::max<std::int64_t>(0, lo >= 0 ? (lo + scale - 1) / scale : 0));
      int q1 = int(std::min<std::int64_t>(pixels.height - 1, hi / scale)) + 1;  // exclusive
      for (int level = 0; q0 < q1; ++level) {
        if (q0 & 1) heap.push_back(node(level, q0++, y));
        if (q1 & 1) heap.push_back(node(level, --q1, y));
        q0 >>= 1, q1 >>= 1;
      }
      std::make_heap(heap.begin(), heap.end(), std::greater<>());
      while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), std::greater<>());
        const Node n = heap.back();
        heap.pop_back();
        const int w = half[std::size_t(n.distance)];
        bool adds = false;
        for (const Run& r : tree.levels[std::size_t(n.level)].row(n.index)) {
          if (!cover.holds({scale * r.begin - w, scale * r.end + w})) {
            adds = true;
            break;
          }
        }
        if (!adds) continue;
        if (n.level <= kScanLevel) {  // a few rows: each widened exactly
          const int first = n.index << n.level;
          const int last = std::min(pixels.height, (n.index + 1) << n.level);
          for (int q = first; q < last; ++q) {
            const std::int64_t top = std::int64_t(scale) * q;
            const std::int64_t d = std::max<std::int64_t>({0, top - y, y - (top + scale - 1)});
            if (d > reach) continue;
            const int wq = half[std::size_t(d)];
            for (const Run& r : pixels.row(q)) {
              const Run widened{scale * r.begin - wq, scale * r.end + wq};
              if (!cover.holds(widened)) cover.add(widened);
            }
          }
          continue;
        }
        for (const int child : {2 * n.index, 2 * n.index + 1}) {
          if (child < tree.levels[std::size_t(n.level - 1)].height) {
            heap.push_back(node(n.level - 1, child, y));
            std::push_heap(heap.begin(), heap.end(), std::greater<>());
          }
        }
      }
      normalise_runs(cover.runs(), width);
      block_runs[b].insert(block_runs[b].end(), cover.runs().begin(), cover.runs().end());
      block_ends[b].push_back(std::uint32_t(block_runs[b].size()));
    }
  });
  for (std::size_t b = 0; b < block_runs.size(); ++b) {
    std::uint32_t from = 0;
    for (const std::uint32_t end : block_ends[b]) {
      out.append_row({block_runs[b].data() + from, block_runs[b].data() + end});
      from = end;
    }
  }
  out.finish();
  return out;
}

}  // namespace morphox::trace
