// Growing the required and outline cell regions (docs/tracing.md, "How", steps 1-4).
// Distances are in cells.

#include "renderer/trace/cage_regions.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "core/geometry.h"

namespace morphox::trace {
namespace {

double required_radius(double margin) {
  return margin * kFine + kRootTwo;
}
// `gap`: px beyond the required radius.
double outline_radius(double margin, double gap) {
  return required_radius(margin) + gap * kFine;
}

// Makes `outline` a union of whole lattice blocks (`lattice` × `lattice` cells, aligned to the
// grid): a block stays when all its cells are in. Pinches between blocks are broken by clearing
// a block holding no required cell (never needed for one: with the gaps of lattice_cells, a
// block beside a block with a required cell lies within the outline radius, so it stays).
// False if a pinch could only be broken at a required block.
bool block_outline(CellGrid& outline, const CellGrid& required, int lattice) {
  const int bw = outline.width / lattice, bh = outline.height / lattice;
  CellGrid blocks(bw, bh), keep(bw, bh);
  for (int by = 0; by < bh; ++by) {
    for (int bx = 0; bx < bw; ++bx) {
      bool all = true, any_required = false;
      for (int j = 0; j < lattice; ++j) {
        for (int i = 0; i < lattice; ++i) {
          all = all && outline.in(bx * lattice + i, by * lattice + j);
          any_required = any_required || required.in(bx * lattice + i, by * lattice + j);
        }
      }
      blocks.set(bx, by, all);
      keep.set(bx, by, any_required);
      if (any_required && !all) return false;
    }
  }
  fill_holes(blocks);
  if (!remove_pinches(blocks, keep)) return false;
  for (int y = 0; y < outline.height; ++y) {
    for (int x = 0; x < outline.width; ++x) {
      outline.set(x, y, blocks.in(x / lattice, y / lattice));
    }
  }
  return true;
}

// Joins the shapes (components of `regions.required`) by a minimum spanning tree of straight
// bridges between their nearest visible cells, found by one breadth-first search from all
// visible cells at once. Each bridge is widened like a line of visible pixels would be.
void add_bridges(const Frame& frame, const std::vector<int>& labels, int shapes, double r_req,
                 double r_out, Regions& regions) {
  const CellGrid& visible = frame.visible;
  const int w = visible.width;
  std::vector<int> owner(labels.size(), -1);
  std::vector<std::size_t> source(labels.size(), 0);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!visible.cells[i]) continue;
    owner[i] = labels[i];
    source[i] = i;
    queue.push_back(i);
  }
  using Candidate = std::tuple<std::int64_t, std::size_t, std::size_t>;  // squared length, ends
  std::map<std::pair<int, int>, Candidate> best;
  constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  auto length2 = [&](std::size_t a, std::size_t b) {
    const std::int64_t dx = std::int64_t(a % w) - std::int64_t(b % w);
    const std::int64_t dy = std::int64_t(a / w) - std::int64_t(b / w);
    return dx * dx + dy * dy;
  };
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t c = queue[head];
    const int x = int(c % w), y = int(c / w);
    for (const auto& s : kSteps) {
      if (!visible.inside(x + s[0], y + s[1])) continue;
      const std::size_t n = visible.index(x + s[0], y + s[1]);
      if (owner[n] < 0) {
        owner[n] = owner[c];
        source[n] = source[c];
        queue.push_back(n);
      } else if (owner[n] != owner[c]) {
        std::size_t a = source[c], b = source[n];
        int la = owner[c], lb = owner[n];
        if (la > lb) std::swap(la, lb), std::swap(a, b);
        const Candidate candidate{length2(a, b), a, b};
        auto [it, inserted] = best.emplace(std::pair(la, lb), candidate);
        if (!inserted && candidate < it->second) it->second = candidate;
      }
    }
  }
  std::vector<std::tuple<Candidate, int, int>> edges;
  for (const auto& [pair, candidate] : best) edges.emplace_back(candidate, pair.first, pair.second);
  std::sort(edges.begin(), edges.end());
  std::vector<int> parent(shapes);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [candidate, la, lb] : edges) {
    const int ra = root(la), rb = root(lb);
    if (ra == rb) continue;
    parent[std::max(ra, rb)] = std::min(ra, rb);
    ++regions.bridges;
    const auto [len2, a, b] = candidate;
    const Vec2 pa{double(a % w) + 0.5, double(a / w) + 0.5};
    const Vec2 pb{double(b % w) + 0.5, double(b / w) + 0.5};
    regions.bridge_lines.push_back({pa, pb});
    const int reach = int(std::ceil(r_out)) + 1;
    const int xa = std::max(0, int(std::min(pa.x, pb.x)) - reach);
    const int xb = std::min(w - 1, int(std::max(pa.x, pb.x)) + reach);
    const int ya = std::max(0, int(std::min(pa.y, pb.y)) - reach);
    const int yb = std::min(visible.height - 1, int(std::max(pa.y, pb.y)) + reach);
    for (int y = ya; y <= yb; ++y) {
      for (int x = xa; x <= xb; ++x) {
        const double d = distance_to_segment({x + 0.5, y + 0.5}, pa, pb);
        if (d <= r_req) regions.required.set(x, y, true);
        if (d <= r_out) regions.outline.set(x, y, true);
      }
    }
  }
}

}  // namespace

PixelMask visible_pixels(const Image& image, double alpha) {
  PixelMask mask;
  mask.width = image.width();
  mask.height = image.height();
  mask.visible.assign(std::size_t(image.width()) * image.height(), 0);
  mask.x0 = image.width(), mask.y0 = image.height();
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (!(double(image.at(x, y)[3]) > alpha)) continue;
      mask.visible[std::size_t(y) * image.width() + x] = 1;
      ++mask.count;
      mask.x0 = std::min(mask.x0, x), mask.y0 = std::min(mask.y0, y);
      mask.x1 = std::max(mask.x1, x + 1), mask.y1 = std::max(mask.y1, y + 1);
    }
  }
  return mask;
}

Frame make_frame(const PixelMask& mask, int pad) {
  Frame f;
  f.origin_x = mask.x0 - pad;
  f.origin_y = mask.y0 - pad;
  f.visible =
      CellGrid((mask.x1 - mask.x0 + 2 * pad) * kFine, (mask.y1 - mask.y0 + 2 * pad) * kFine);
  for (int y = mask.y0; y < mask.y1; ++y) {
    for (int x = mask.x0; x < mask.x1; ++x) {
      if (!mask.visible[std::size_t(y) * mask.width + x]) continue;
      const int cx = (x - f.origin_x) * kFine, cy = (y - f.origin_y) * kFine;
      for (int j = 0; j < kFine; ++j) {
        for (int i = 0; i < kFine; ++i) f.visible.set(cx + i, cy + j, true);
      }
    }
  }
  return f;
}

std::optional<Regions> grow(const Frame& frame, double margin, double gap, int lattice,
                            bool bridge) {
  const std::vector<std::int64_t> d2 = squared_distance_transform(frame.visible);
  const double r_req = required_radius(margin);
  const double r_out = outline_radius(margin, gap);
  Regions regions;
  regions.required = CellGrid(frame.visible.width, frame.visible.height);
  regions.outline = regions.required;
  for (std::size_t i = 0; i < d2.size(); ++i) {
    regions.required.cells[i] = double(d2[i]) <= r_req * r_req;
    regions.outline.cells[i] = double(d2[i]) <= r_out * r_out;
  }
  const std::vector<int> labels = label_components(regions.required, regions.shapes);
  if (bridge && regions.shapes > 1) {
    add_bridges(frame, labels, regions.shapes, r_req, r_out, regions);
  }
  fill_holes(regions.required);
  for (std::size_t i = 0; i < d2.size(); ++i) regions.outline.cells[i] |= regions.required.cells[i];
  fill_holes(regions.outline);
  if (lattice > 1 && !block_outline(regions.outline, regions.required, lattice)) {
    return std::nullopt;
  }
  // Cells at a pinch are never required (they lie within one cell of an outside cell).
  if (!remove_pinches(regions.outline, regions.required)) {
    throw std::logic_error("trace_cage: a required cell sits at a pinch of the outline");
  }
  const auto first = std::find(regions.required.cells.begin(), regions.required.cells.end(), 1);
  const std::size_t f = std::size_t(first - regions.required.cells.begin());
  keep_component_of(regions.outline, int(f % frame.visible.width), int(f / frame.visible.width));
  return regions;
}

}  // namespace morphox::trace
