// Polishing the traced outline (docs/tracing.md, "How", steps 6-8): CGAL's simplification,
// merging short edges under the regions, the containment check, splitting to a count.

#include "renderer/trace/cage_polish.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>

#include "core/geometry.h"
#include "core/polygon.h"

namespace morphox::trace {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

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

}  // namespace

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

}  // namespace morphox::trace
