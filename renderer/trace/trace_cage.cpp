// The tracer (docs/tracing.md): pixels → cells → grown regions → lattice outline → simplified
// cage. Distances are in cells (kFine cells per pixel side) until the very end.

#include "renderer/trace/trace_cage.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/geometry.h"
#include "core/polygon.h"
#include "renderer/trace/cell_grid.h"

namespace morphox {
namespace {

using trace::CellGrid;

// Cells per pixel side. A cell's half-diagonal (√2/2 cells = 0.18 px) and the slack below sum
// to 0.884 px, inside the promised +1 px (docs/tracing.md, "Bounds").
constexpr int kFine = 4;
const double kRootTwo = std::sqrt(2.0);
// Edges shorter than this (px) lose a corner wherever that keeps the promises (docs/tracing.md).
constexpr double kMinEdge = 1.0;

// The vertex lattice, in cells (1, 2 or 4: 0.25, 0.5 or 1 px), for a tolerance in px. Every
// vertex is a lattice point, so no edge is shorter than one lattice step. A coarser lattice
// costs simplification distance (simplification_tolerance) and so vertices; from these
// tolerances on it costs few (the star of examples/01: 22 vertices instead of 20 at 3 px, 20
// instead of 18 at 6 px), and enough distance is left that a block next to a required block
// is always whole (see block_outline).
int lattice_cells(double tolerance) {
  if (tolerance >= 6.0) return 4;
  if (tolerance >= 3.0) return 2;
  return 1;
}

// Of the promised closeness margin + tolerance + 1 px, the construction needs
// margin + tolerance + 0.884 px; this much of the rest goes to the simplification.
constexpr double kCloseSlack = 0.1;

// How far (px) the simplification may move the outline, and the outline gap beyond the
// required region (px): the gap exceeds the distance by k√2/4 px (containment), and the two
// sum to the tolerance + 0.354 px + kCloseSlack (closeness; docs/tracing.md, "Bounds").
double simplification_tolerance(double tolerance, int lattice) {
  return std::max(0.0, (tolerance + kCloseSlack - (lattice - 1) * kRootTwo / kFine) / 2);
}
double outline_gap(double simplification, int lattice) {
  return simplification + lattice * kRootTwo / kFine;
}

struct PixelMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> visible;
  int count = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box of the visible pixels, [x0, x1) × [y0, y1)
};

PixelMask visible_pixels(const Image& image, double alpha) {
  PixelMask mask;
  mask.width = image.width;
  mask.height = image.height;
  mask.visible.assign(std::size_t(image.width) * image.height, 0);
  mask.x0 = image.width, mask.y0 = image.height;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!(double(image.at(x, y)[3]) > alpha)) continue;
      mask.visible[std::size_t(y) * image.width + x] = 1;
      ++mask.count;
      mask.x0 = std::min(mask.x0, x), mask.y0 = std::min(mask.y0, y);
      mask.x1 = std::max(mask.x1, x + 1), mask.y1 = std::max(mask.y1, y + 1);
    }
  }
  return mask;
}

// The cell grid over the visible pixels' bounding box grown by `pad` pixels.
struct Frame {
  int origin_x = 0;  // pixel position of cell (0, 0)'s top-left corner
  int origin_y = 0;
  CellGrid visible;
};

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

// The region the cage must contain (`required`: every point within the margin of a visible
// pixel lies in one of its cells) and the wider region whose outline is simplified
// (`outline`: required plus the slack the simplification may cut back).
// `allowed` is the outline region before it is made of whole lattice blocks: every point of
// it is close enough, so corner merges may cross any of it.
struct Regions {
  CellGrid required;
  CellGrid outline;
  CellGrid allowed;
  int shapes = 0;
  int bridges = 0;
};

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
  trace::fill_holes(blocks);
  if (!trace::remove_pinches(blocks, keep)) return false;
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

// The regions for an outline `gap` px beyond the required one, on a `lattice`-cell lattice;
// nothing if the lattice cannot keep the required region whole (block_outline).
std::optional<Regions> grow(const Frame& frame, double margin, double gap, int lattice,
                            bool bridge) {
  const std::vector<std::int64_t> d2 = trace::squared_distance_transform(frame.visible);
  const double r_req = required_radius(margin);
  const double r_out = outline_radius(margin, gap);
  Regions regions;
  regions.required = CellGrid(frame.visible.width, frame.visible.height);
  regions.outline = regions.required;
  for (std::size_t i = 0; i < d2.size(); ++i) {
    regions.required.cells[i] = double(d2[i]) <= r_req * r_req;
    regions.outline.cells[i] = double(d2[i]) <= r_out * r_out;
  }
  const std::vector<int> labels = trace::label_components(regions.required, regions.shapes);
  if (bridge && regions.shapes > 1) {
    add_bridges(frame, labels, regions.shapes, r_req, r_out, regions);
  }
  trace::fill_holes(regions.required);
  for (std::size_t i = 0; i < d2.size(); ++i) regions.outline.cells[i] |= regions.required.cells[i];
  trace::fill_holes(regions.outline);
  regions.allowed = regions.outline;
  if (lattice > 1 && !block_outline(regions.outline, regions.required, lattice)) {
    return std::nullopt;
  }
  // Cells at a pinch are never required (they lie within one cell of an outside cell).
  if (!trace::remove_pinches(regions.outline, regions.required)) {
    throw std::logic_error("trace_cage: a required cell sits at a pinch of the outline");
  }
  const auto first = std::find(regions.required.cells.begin(), regions.required.cells.end(), 1);
  const std::size_t f = std::size_t(first - regions.required.cells.begin());
  trace::keep_component_of(regions.outline, int(f % frame.visible.width),
                           int(f / frame.visible.width));
  return regions;
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Simplifies the lattice outline so that no removed corner is farther than `distance` px from
// its replacement edge; CGAL keeps the polygon simple while it removes corners (and keeps the
// others where they are, on the lattice).
std::vector<Vec2> simplify(const std::vector<std::array<std::int64_t, 2>>& corners,
                           double distance) {
  CGAL::Polygon_2<Kernel> polygon;
  for (const auto& c : corners) polygon.push_back(Kernel::Point_2(double(c[0]), double(c[1])));
  namespace PS = CGAL::Polyline_simplification_2;
  const double limit = distance * kFine;
  const CGAL::Polygon_2<Kernel> simplified = PS::simplify(
      polygon, PS::Squared_distance_cost(), PS::Stop_above_cost_threshold(limit * limit));
  std::vector<Vec2> result;
  for (const auto& p : simplified.vertices()) result.push_back({p.x(), p.y()});
  return result;
}

// Whether every required cell's centre is inside the cage: a check of the bounds the
// construction guarantees (docs/tracing.md), cheap next to the rest.
bool contains_required(const std::vector<Vec2>& cage, const CellGrid& required) {
  std::vector<double> crossings;
  const std::size_t n = cage.size();
  for (int y = 0; y < required.height; ++y) {
    const double cy = y + 0.5;
    crossings.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = cage[i], b = cage[(i + 1) % n];
      if ((a.y > cy) == (b.y > cy)) continue;
      crossings.push_back(a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x));
    }
    std::sort(crossings.begin(), crossings.end());
    for (int x = 0; x < required.width; ++x) {
      if (!required.in(x, y)) continue;
      const double cx = x + 0.5;
      const auto below = std::lower_bound(crossings.begin(), crossings.end(), cx);
      if ((below - crossings.begin()) % 2 == 0) return false;
    }
  }
  return true;
}

// Segments a-b and c-d share a point (lattice or half-lattice coordinates: exact).
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto side = [](Vec2 p, Vec2 q, Vec2 r) {
    const double v = cross(q - p, r - p);
    return (v > 0) - (v < 0);
  };
  auto within = [](Vec2 p, Vec2 q, Vec2 r) {  // r on the line pq: inside its box?
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  const int d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(a, b, c)) || (d2 == 0 && within(a, b, d)) ||
         (d3 == 0 && within(c, d, a)) || (d4 == 0 && within(c, d, b));
}

// Whether corner i of `cage` (in cells) can go while keeping every promise: the new edge
// meets no other edge, the triangle given up holds no required cell (nor comes within a
// half-diagonal of one), and the new edge runs through allowed cells only (closeness).
bool can_remove(const std::vector<Vec2>& cage, std::size_t i, const Regions& regions) {
  const std::size_t n = cage.size();
  const Vec2 u = cage[(i + n - 1) % n], v = cage[i], w = cage[(i + 1) % n];
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (j + 1) % n;
    if (j == (i + n - 1) % n || j == i || k == (i + n - 1) % n || j == (i + 1) % n) continue;
    if (segments_meet(u, w, cage[j], cage[k])) return false;
  }
  const double reach = kRootTwo / 2 + 1e-9;
  const int x0 = std::max(0, int(std::floor(std::min({u.x, v.x, w.x}))) - 1);
  const int x1 = std::min(regions.required.width - 1, int(std::max({u.x, v.x, w.x})) + 1);
  const int y0 = std::max(0, int(std::floor(std::min({u.y, v.y, w.y}))) - 1);
  const int y1 = std::min(regions.required.height - 1, int(std::max({u.y, v.y, w.y})) + 1);
  const std::array<Vec2, 3> triangle{u, v, w};
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (!regions.required.in(x, y)) continue;
      const Vec2 c{x + 0.5, y + 0.5};
      if (point_in_polygon(triangle, c) || distance_to_segment(c, u, w) < reach) return false;
    }
  }
  const int steps = int(std::ceil(length(w - u) * 2)) + 1;
  for (int s = 0; s <= steps; ++s) {
    const Vec2 p = u + (double(s) / steps) * (w - u);
    const int cx = std::min(int(p.x), regions.outline.width - 1);
    const int cy = std::min(int(p.y), regions.outline.height - 1);
    if (!regions.allowed.in(cx, cy)) return false;
  }
  return true;
}

// Removes corners of edges shorter than `min_edge` cells where can_remove allows, first
// corner first, until no more can go: the simplification keeps such slivers at sharp turns.
void merge_short_edges(std::vector<Vec2>& cage, const Regions& regions, double min_edge) {
  for (bool changed = true; changed && cage.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < cage.size() && cage.size() > 3; ++i) {
      const std::size_t n = cage.size();
      const double shortest =
          std::min(length(cage[i] - cage[(i + n - 1) % n]), length(cage[(i + 1) % n] - cage[i]));
      if (shortest >= min_edge || !can_remove(cage, i, regions)) continue;
      cage.erase(cage.begin() + std::ptrdiff_t(i));
      changed = true;
    }
  }
}

struct Attempt {
  std::vector<Vec2> vertices;  // pixel space
  int shapes = 0;
  int bridges = 0;
  double lattice = 0.0;  // px
};

// The cage on the lattice lattice_cells(tolerance), or on a finer one where a coarser one cannot
// keep every promise (a safeguard: docs/tracing.md).
Attempt trace_once(const PixelMask& mask, const TraceOptions& options, double tolerance) {
  const int pad = int(std::ceil(options.margin + tolerance / 2)) + 3;
  const Frame frame = make_frame(mask, pad);
  for (int lattice = lattice_cells(tolerance);; lattice /= 2) {
    const double simplification = simplification_tolerance(tolerance, lattice);
    const std::optional<Regions> regions =
        grow(frame, options.margin, outline_gap(simplification, lattice), lattice, true);
    if (!regions) continue;
    std::vector<Vec2> cage = simplify(trace::trace_boundary(regions->outline), simplification);
    merge_short_edges(cage, *regions, kMinEdge * kFine);
    if (!contains_required(cage, regions->required)) {
      if (lattice > 1) continue;
      throw std::logic_error("trace_cage: the cage misses a required cell");
    }
    for (Vec2& v : cage) {
      v = {frame.origin_x + v.x / kFine, frame.origin_y + v.y / kFine};
    }
    return {std::move(cage), regions->shapes, regions->bridges, double(lattice) / kFine};
  }
}

// The visible pixels of the shape with the most of them (the first such in row order).
PixelMask largest_shape(const PixelMask& mask, double margin, int& shapes) {
  const Frame frame = make_frame(mask, int(std::ceil(margin)) + 3);
  const Regions regions = *grow(frame, margin, outline_gap(0.0, 1), 1, false);
  int count = 0;
  const std::vector<int> labels = trace::label_components(regions.required, count);
  shapes = count;
  std::vector<int> pixels(count, 0);
  auto label_of = [&](int x, int y) {
    return labels[frame.visible.index((x - frame.origin_x) * kFine, (y - frame.origin_y) * kFine)];
  };
  for (int y = mask.y0; y < mask.y1; ++y) {
    for (int x = mask.x0; x < mask.x1; ++x) {
      if (mask.visible[std::size_t(y) * mask.width + x]) ++pixels[label_of(x, y)];
    }
  }
  const int keep = int(std::max_element(pixels.begin(), pixels.end()) - pixels.begin());
  PixelMask kept = mask;
  kept.count = 0;
  kept.x0 = mask.width, kept.y0 = mask.height, kept.x1 = 0, kept.y1 = 0;
  for (int y = mask.y0; y < mask.y1; ++y) {
    for (int x = mask.x0; x < mask.x1; ++x) {
      std::uint8_t& v = kept.visible[std::size_t(y) * mask.width + x];
      if (!v) continue;
      v = label_of(x, y) == keep;
      if (!v) continue;
      ++kept.count;
      kept.x0 = std::min(kept.x0, x), kept.y0 = std::min(kept.y0, y);
      kept.x1 = std::max(kept.x1, x + 1), kept.y1 = std::max(kept.y1, y + 1);
    }
  }
  return kept;
}

// Splits the longest edge (the first of equals) at its midpoint until there are `n` vertices:
// the polygon, and so every bound, is unchanged. False (and as many as could be) if that
// would leave an edge shorter than `min_edge` px.
bool split_to(std::vector<Vec2>& cage, int n, double min_edge) {
  while (int(cage.size()) < n) {
    std::size_t longest = 0;
    double longest_length = -1.0;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      const double l = length(cage[(i + 1) % cage.size()] - cage[i]);
      if (l > longest_length) longest_length = l, longest = i;
    }
    if (longest_length < 2 * min_edge) return false;
    const Vec2 a = cage[longest], b = cage[(longest + 1) % cage.size()];
    cage.insert(cage.begin() + std::ptrdiff_t(longest) + 1, {(a.x + b.x) / 2, (a.y + b.y) / 2});
  }
  return true;
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::string trace_options_error(const TraceOptions& options) {
  if (!(options.alpha >= 0.0 && options.alpha < 1.0)) {
    return "alpha: must be at least 0 and below 1, got " + number_text(options.alpha);
  }
  if (!(options.margin >= 0.0 && options.margin <= 1000.0)) {
    return "margin: must be between 0 and 1000 px, got " + number_text(options.margin);
  }
  if (!(options.tolerance >= 0.0 && options.tolerance <= 1000.0)) {
    return "tolerance: must be between 0 and 1000 px, got " + number_text(options.tolerance);
  }
  if (options.vertices && (*options.vertices < 3 || *options.vertices > 100000)) {
    return "vertices: must be between 3 and 100000, got " + std::to_string(*options.vertices);
  }
  return "";
}

TracedCage trace_cage(const Image& image, const TraceOptions& options) {
  if (const std::string error = trace_options_error(options); !error.empty()) {
    throw TraceError(error);
  }
  PixelMask mask = visible_pixels(image, options.alpha);
  if (mask.count == 0) {
    throw TraceError("no pixel has alpha above " + number_text(options.alpha) +
                     " (the image is fully transparent there), so there is no shape to trace");
  }
  TracedCage result;
  int shapes_before = 0;
  if (options.largest) mask = largest_shape(mask, options.margin, shapes_before);
  result.visible_pixels = mask.count;

  Attempt attempt;
  if (!options.vertices) {
    result.tolerance = options.tolerance;
    attempt = trace_once(mask, options, options.tolerance);
  } else {
    // The smallest tolerance (to 1/1024 of the range) whose cage needs no more than n corners.
    const int n = *options.vertices;
    double low = 0.0;
    double high = std::max(mask.x1 - mask.x0, mask.y1 - mask.y0) / 2.0 + 1.0;
    attempt = trace_once(mask, options, low);
    result.tolerance = low;
    if (int(attempt.vertices.size()) > n) {
      Attempt at_high = trace_once(mask, options, high);
      if (int(at_high.vertices.size()) > n) {
        throw TraceError("vertices: " + std::to_string(n) + " are too few for this shape; " +
                         "the fewest the tracer reaches is " +
                         std::to_string(at_high.vertices.size()));
      }
      for (int step = 0; step < 10; ++step) {
        const double mid = (low + high) / 2;
        Attempt at_mid = trace_once(mask, options, mid);
        if (int(at_mid.vertices.size()) <= n) {
          high = mid;
          at_high = std::move(at_mid);
        } else {
          low = mid;
        }
      }
      attempt = std::move(at_high);
      result.tolerance = high;
    }
    if (!split_to(attempt.vertices, n, attempt.lattice)) {
      throw TraceError("vertices: " + std::to_string(n) + " are too many for this shape; " +
                       "edges of at least " + number_text(attempt.lattice) + " px allow at most " +
                       std::to_string(attempt.vertices.size()));
    }
  }
  result.vertices = std::move(attempt.vertices);
  result.shapes = options.largest ? shapes_before : attempt.shapes;
  result.bridges = attempt.bridges;
  result.lattice = attempt.lattice;
  result.shortest_edge = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result.vertices.size(); ++i) {
    result.shortest_edge =
        std::min(result.shortest_edge,
                 length(result.vertices[(i + 1) % result.vertices.size()] - result.vertices[i]));
  }
  return result;
}

}  // namespace morphox
