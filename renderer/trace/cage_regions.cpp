// Growing the required and outline cell regions (docs/tracing.md, "How", steps 1-4), on
// run-length grids. Distances are in cells.

#include "renderer/trace/cage_regions.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Hilbert_policy_tags.h>
#include <CGAL/Hilbert_sort_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "core/geometry.h"
#include "renderer/trace/run_dilation.h"

namespace morphox::trace {
namespace {

double required_radius(double margin) {
  return margin * kFine + kRootTwo;
}
// `gap`: px beyond the required radius.
double outline_radius(double margin, double gap) {
  return required_radius(margin) + gap * kFine;
}

// The largest integer squared distance d² with double(d²) ≤ r² (the comparison of the
// distance field with a radius: d² is an integer, exact in a double).
std::int64_t squared_threshold(double r) {
  return std::int64_t(std::floor(r * r));
}

// Makes `outline` a union of whole lattice blocks (`lattice` × `lattice` cells, aligned to the
// grid): a block stays when all its cells are in. Pinches between blocks are broken by clearing
// a block holding no required cell (never needed for one: with the gaps of lattice_cells, a
// block beside a block with a required cell lies within the outline radius, so it stays).
// False if a block with a required cell is not whole or a pinch could only be broken at one.
bool block_outline(RunGrid& outline, const RunGrid& required, int lattice) {
  RunGrid blocks = whole_blocks(outline, lattice);
  const RunGrid keep = touched_blocks(required, lattice);
  if (!contains(blocks, keep)) return false;
  blocks = fill_holes(blocks);
  if (!remove_pinches(blocks, keep)) return false;
  outline = block_cells(blocks, lattice, outline.width, outline.height);
  return true;
}

// The cells of row y whose centres are within r of segment a-b: an interval (the capsule is
// convex), found from its closed form and settled with the exact test, so that it holds
// exactly the cells for which distance_to_segment(centre) ≤ r.
std::optional<Run> capsule_row(Vec2 a, Vec2 b, double r, int y, int width) {
  const double cy = y + 0.5;
  double lo = 1e300, hi = -1e300;
  auto take = [&](double l, double h) {
    if (l <= h) lo = std::min(lo, l), hi = std::max(hi, h);
  };
  for (const Vec2 p : {a, b}) {
    const double dy = cy - p.y;
    if (std::abs(dy) <= r) {
      const double w = std::sqrt(r * r - dy * dy);
      take(p.x - w, p.x + w);
    }
  }
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  if (len2 > 0) {
    // Projection in [0, len2] and distance to the line ≤ r, both linear in x.
    double l = -1e300, h = 1e300;
    auto within = [&](double slope, double offset, double min, double max) {  // min ≤ s·x + o ≤ max
      if (slope == 0) {
        if (offset < min || offset > max) l = 1e300, h = -1e300;
        return;
      }
      double x0 = (min - offset) / slope, x1 = (max - offset) / slope;
      if (x0 > x1) std::swap(x0, x1);
      l = std::max(l, x0), h = std::min(h, x1);
    };
    within(d.x, (cy - a.y) * d.y - a.x * d.x, 0.0, len2);
    const double root = std::sqrt(len2);
    within(-d.y, d.x * (cy - a.y) + d.y * a.x, -r * root, r * root);
    take(l, h);
  }
  if (lo > hi) return std::nullopt;
  auto inside = [&](int x) {
    return x >= 0 && x < width && distance_to_segment({x + 0.5, cy}, a, b) <= r;
  };
  int x0 = int(std::clamp(std::ceil(lo - 0.5), -1.0, double(width)));
  int x1 = int(std::clamp(std::floor(hi - 0.5), -1.0, double(width)));
  if (x0 > x1) std::swap(x0, x1);
  // Rounding moves the ends by a cell at most; the capsule keeps them within [x0 - 1, x1 + 1].
  while (x0 <= x1 + 1 && !inside(x0)) ++x0;
  if (x0 > x1 + 1) return std::nullopt;
  while (inside(x0 - 1)) --x0;
  x1 = std::max(x1, x0);
  while (x1 > x0 && !inside(x1)) --x1;
  while (inside(x1 + 1)) ++x1;
  return Run{x0, x1 + 1};
}

// Adds the cells within r of segment a-b to `grid`.
void add_capsule(RunGrid& grid, Vec2 a, Vec2 b, double r) {
  const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - r)) - 1);
  const int y1 = std::min(grid.height - 1, int(std::ceil(std::max(a.y, b.y) + r)) + 1);
  RunGrid out = RunGrid::building(grid.width, grid.height);
  std::vector<Run> runs;
  for (int y = 0; y < grid.height; ++y) {
    runs.assign(grid.row(y).begin(), grid.row(y).end());
    if (y >= y0 && y <= y1) {
      if (const std::optional<Run> run = capsule_row(a, b, r, y, grid.width)) {
        runs.push_back(*run);
        normalise_runs(runs, grid.width);
      }
    }
    out.append_row(runs);
  }
  out.finish();
  grid = std::move(out);
}

// The visible pixels with a 4-neighbour that is not visible (frame pixel coordinates), each
// with the label of its shape: the nearest visible pixel of one shape to another is one.
struct RimPixel {
  int x = 0;
  int y = 0;
  int label = 0;
};

std::vector<RimPixel> rim_pixels(const Frame& frame, const RunGrid& required,
                                 const std::vector<int>& labels) {
  const RunGrid rim = rim_of(frame.pixels);
  std::vector<RimPixel> out;
  for (int y = 0; y < rim.height; ++y) {
    for (const Run& run : rim.row(y)) {
      // A rim run lies within one pixel run, whose cells are all in one required run.
      const std::ptrdiff_t at = required.run_at(kFine * run.begin, kFine * y);
      if (at < 0) throw std::logic_error("trace_cage: a visible pixel is not required");
      for (int x = run.begin; x < run.end; ++x) out.push_back({x, y, labels[std::size_t(at)]});
    }
  }
  return out;
}

// Joins the shapes (components of `regions.required`) by a minimum spanning tree of straight
// bridges between visible pixels: the Euclidean minimum spanning tree of the shapes, from the
// Delaunay triangulation of their rim pixels' centres (which holds it: an edge outside it
// is the longest of some triangle). Each bridge is widened like a line of visible pixels
// would be. The triangulation is built in a Hilbert order and pairs are compared by length,
// then pixel order: the same bridges on every run.
std::vector<std::array<Vec2, 2>> choose_bridges(const Frame& frame, const Regions& regions,
                                                const std::vector<int>& labels) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
  const std::vector<RimPixel> rim = rim_pixels(frame, regions.required, labels);
  std::vector<Kernel::Point_2> points;
  points.reserve(rim.size());
  for (const RimPixel& p : rim) points.emplace_back(p.x, p.y);
  std::vector<std::uint32_t> order(rim.size());
  std::iota(order.begin(), order.end(), 0);
  using Map = CGAL::Pointer_property_map<Kernel::Point_2>::const_type;
  const Map map = CGAL::make_property_map(std::as_const(points));
  using Traits = CGAL::Spatial_sort_traits_adapter_2<Kernel, Map>;
  CGAL::Hilbert_sort_2<Traits, CGAL::Hilbert_sort_median_policy>(Traits(map))(order.begin(),
                                                                              order.end());
  Delaunay dt;
  Delaunay::Face_handle hint;
  for (const std::uint32_t i : order) {
    const Delaunay::Vertex_handle v = dt.insert(points[i], hint);
    v->info() = i;
    hint = v->face();
  }
  // For each pair of shapes, its shortest triangulation edge: (squared length, ends).
  using Candidate = std::tuple<std::int64_t, std::uint32_t, std::uint32_t>;
  std::map<std::pair<int, int>, Candidate> best;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::uint32_t a = e->first->vertex(Delaunay::cw(e->second))->info();
    std::uint32_t b = e->first->vertex(Delaunay::ccw(e->second))->info();
    int la = rim[a].label, lb = rim[b].label;
    if (la == lb) continue;
    if (la > lb || (la == lb && a > b)) std::swap(la, lb), std::swap(a, b);
    const std::int64_t dx = rim[a].x - rim[b].x, dy = rim[a].y - rim[b].y;
    const Candidate candidate{dx * dx + dy * dy, std::min(a, b), std::max(a, b)};
    auto [it, inserted] = best.emplace(std::pair(la, lb), candidate);
    if (!inserted && candidate < it->second) it->second = candidate;
  }
  std::vector<std::tuple<Candidate, int, int>> edges;
  for (const auto& [pair, candidate] : best) edges.emplace_back(candidate, pair.first, pair.second);
  std::sort(edges.begin(), edges.end());
  std::vector<int> parent(std::size_t(regions.shapes));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[std::size_t(i)] != i)
      i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  };
  std::vector<std::array<Vec2, 2>> lines;
  for (const auto& [candidate, la, lb] : edges) {
    const int ra = root(la), rb = root(lb);
    if (ra == rb) continue;
    parent[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
    const auto [len2, a, b] = candidate;
    auto centre = [&](const RimPixel& p) {  // image pixels
      return Vec2{frame.origin_x + p.x + 0.5, frame.origin_y + p.y + 0.5};
    };
    lines.push_back({centre(rim[a]), centre(rim[b])});
  }
  return lines;
}

// Adds the bridges (image pixels) to the regions, each widened like a line of visible pixels.
void add_bridges(const Frame& frame, const std::vector<std::array<Vec2, 2>>& lines, double r_req,
                 double r_out, Regions& regions) {
  for (const auto& [a, b] : lines) {
    auto cells = [&](Vec2 p) {
      return Vec2{(p.x - frame.origin_x) * kFine, (p.y - frame.origin_y) * kFine};
    };
    const Vec2 pa = cells(a), pb = cells(b);
    ++regions.bridges;
    regions.bridge_lines.push_back({pa, pb});
    add_capsule(regions.required, pa, pb, r_req);
    add_capsule(regions.outline, pa, pb, r_out);
  }
}

}  // namespace

PixelMask visible_pixels(const float* alpha, std::size_t stride, int width, int height,
                         double threshold) {
  PixelMask mask;
  mask.width = width;
  mask.height = height;
  mask.runs = RunGrid::building(width, height);
  mask.x0 = width, mask.y0 = height;
  std::vector<Run> runs;
  for (int y = 0; y < height; ++y) {
    runs.clear();
    const float* row = alpha + std::size_t(y) * std::size_t(width) * stride;
    for (int x = 0; x < width; ++x) {
      if (!(double(row[std::size_t(x) * stride]) > threshold)) continue;
      if (!runs.empty() && runs.back().end == x) {
        runs.back().end = x + 1;
      } else {
        runs.push_back({x, x + 1});
      }
    }
    mask.runs.append_row(runs);
    for (const Run& r : runs) mask.count += r.end - r.begin;
    if (!runs.empty()) {
      mask.x0 = std::min(mask.x0, runs.front().begin), mask.y0 = std::min(mask.y0, y);
      mask.x1 = std::max(mask.x1, runs.back().end), mask.y1 = std::max(mask.y1, y + 1);
    }
  }
  mask.runs.finish();
  return mask;
}

PixelMask visible_pixels(const Image& image, double alpha) {
  PixelMask mask = visible_pixels(image.pixels().empty() ? nullptr : image.pixels().data() + 3, 4,
                                  image.width(), image.height(), alpha);
  mask.visible.assign(std::size_t(image.width()) * std::size_t(image.height()), 0);
  for (int y = 0; y < mask.height; ++y) {
    for (const Run& r : mask.runs.row(y)) {
      std::fill_n(mask.visible.begin() + std::ptrdiff_t(std::size_t(y) * mask.width + r.begin),
                  r.end - r.begin, std::uint8_t(1));
    }
  }
  return mask;
}

Frame make_frame(const PixelMask& mask, int pad) {
  Frame f;
  f.origin_x = mask.x0 - pad;
  f.origin_y = mask.y0 - pad;
  const int pw = mask.x1 - mask.x0 + 2 * pad, ph = mask.y1 - mask.y0 + 2 * pad;
  f.pixels = RunGrid::building(pw, ph);
  f.visible = RunGrid::building(pw * kFine, ph * kFine);
  std::vector<Run> runs, cells;
  for (int y = 0; y < ph; ++y) {
    runs.clear();
    cells.clear();
    const int iy = y + f.origin_y;
    if (iy >= mask.y0 && iy < mask.y1) {
      for (const Run& r : mask.runs.row(iy)) {
        runs.push_back({r.begin - f.origin_x, r.end - f.origin_x});
        cells.push_back({kFine * runs.back().begin, kFine * runs.back().end});
      }
    }
    f.pixels.append_row(runs);
    for (int j = 0; j < kFine; ++j) f.visible.append_row(cells);
  }
  f.pixels.finish();
  f.visible.finish();
  return f;
}

std::optional<Regions> grow(const Frame& frame, double margin, double gap, int lattice, bool bridge,
                            Bridging* reuse) {
  const double r_req = required_radius(margin);
  const double r_out = outline_radius(margin, gap);
  const int width = frame.visible.width, height = frame.visible.height;
  Regions regions;
  regions.required = dilate(frame.pixels, kFine, squared_threshold(r_req), width, height);
  regions.outline = dilate(frame.pixels, kFine, squared_threshold(r_out), width, height);
  const std::vector<int> labels = label_runs(regions.required, regions.shapes);
  if (bridge && regions.shapes > 1) {
    Bridging chosen;
    Bridging& bridging = reuse ? *reuse : chosen;
    if (!bridging.chosen) bridging = {true, choose_bridges(frame, regions, labels)};
    add_bridges(frame, bridging.lines, r_req, r_out, regions);
  }
  regions.required = fill_holes(regions.required);
  regions.outline = fill_holes(unite(regions.outline, regions.required));
  if (lattice > 1 && !block_outline(regions.outline, regions.required, lattice)) {
    return std::nullopt;
  }
  // Cells at a pinch are never required (they lie within one cell of an outside cell).
  if (!remove_pinches(regions.outline, regions.required)) {
    throw std::logic_error("trace_cage: a required cell sits at a pinch of the outline");
  }
  int y = 0;
  while (y < height && regions.required.row(y).empty()) ++y;
  regions.outline = component_of(regions.outline, regions.required.row(y).front().begin, y);
  return regions;
}

}  // namespace morphox::trace
