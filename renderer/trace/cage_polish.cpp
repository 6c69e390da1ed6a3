// Polishing the traced outline (docs/tracing.md, "How", steps 6-8): CGAL's simplification,
// the containment check, merging short edges under exact bounds, splitting to a count.

#include "renderer/trace/cage_polish.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "core/geometry.h"
#include "core/polygon.h"

namespace morphox::trace {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Closeness is not promised along bridges; merges may reach this much farther from one (px).
constexpr double kBridgeSlack = 1.0;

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

// Distance from p to the square of pixel (x, y).
double pixel_distance(Vec2 p, int x, int y) {
  const double dx = std::max({x - p.x, 0.0, p.x - (x + 1)});
  const double dy = std::max({y - p.y, 0.0, p.y - (y + 1)});
  return std::hypot(dx, dy);
}

// Distance from segment a-b to the square of pixel (x, y): 0 when they meet.
double segment_pixel_distance(Vec2 a, Vec2 b, int x, int y) {
  const Vec2 c[4] = {
      {double(x), double(y)}, {x + 1.0, double(y)}, {x + 1.0, y + 1.0}, {double(x), y + 1.0}};
  if (pixel_distance(a, x, y) == 0.0 || pixel_distance(b, x, y) == 0.0) return 0.0;
  double best = std::min(pixel_distance(a, x, y), pixel_distance(b, x, y));
  for (int k = 0; k < 4; ++k) {
    if (segments_meet(a, b, c[k], c[(k + 1) % 4])) return 0.0;
    best = std::min(best, distance_to_segment(c[k], a, b));
  }
  return best;
}

double segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d),
                   distance_to_segment(c, a, b), distance_to_segment(d, a, b)});
}

// Edges p-q and q-r run back over each other.
bool folds(Vec2 p, Vec2 q, Vec2 r) {
  return cross(q - p, r - q) == 0.0 && dot(q - p, r - q) < 0.0;
}

// Replaces the `count` vertices from `first` on (cyclically) by `point`, or by nothing, if
// every promise survives: the new edges keep the margin and the reach, meet no other edge,
// and the region between the old path and the new one holds no visible pixel (so what was
// inside stays inside).
bool try_replace(std::vector<Vec2>& cage, std::size_t first, std::size_t count,
                 std::optional<Vec2> point, const CageBounds& bounds) {
  const std::size_t n = cage.size();
  const std::size_t m = n - count + (point ? 1 : 0);
  if (m < 3) return false;
  const Vec2 before = cage[(first + n - 1) % n], after = cage[(first + count) % n];
  std::vector<Vec2> path{before};  // the new path, before → after
  if (point) path.push_back(*point);
  path.push_back(after);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (path[k] == path[k + 1] || !bounds.clear(path[k], path[k + 1]) ||
        !bounds.close(path[k], path[k + 1])) {
      return false;
    }
  }
  std::vector<Vec2> result;  // in the old order
  std::size_t at = 0;        // where `before` lands
  auto removed = [&](std::size_t k) { return (k + n - first) % n < count; };
  for (std::size_t k = 0; k < n; ++k) {
    if (k == first && point) result.push_back(*point);
    if (removed(k)) continue;
    if (k == (first + n - 1) % n) at = result.size();
    result.push_back(cage[k]);
  }
  for (std::size_t j = at; j + 1 < at + path.size(); ++j) {  // the new edges
    const Vec2 p = result[j % m], q = result[(j + 1) % m];
    if (folds(result[(j + m - 1) % m], p, q) || folds(p, q, result[(j + 2) % m])) return false;
    for (std::size_t k = 0; k < m; ++k) {
      if (k == j % m || (k + 1) % m == j % m || k == (j + 1) % m) continue;
      if (segments_meet(p, q, result[k], result[(k + 1) % m])) return false;
    }
  }
  std::vector<Vec2> loop;  // the old path before → after, then the new one back
  for (std::size_t k = 0; k <= count + 1; ++k) loop.push_back(cage[(first + n - 1 + k) % n]);
  if (point) loop.push_back(*point);
  if (!bounds.encloses_no_pixel(loop)) return false;
  cage = std::move(result);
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

CageBounds::CageBounds(const PixelMask& mask, std::vector<std::array<Vec2, 2>> bridge_lines,
                       double margin, double reach)
    : width_(mask.width),
      height_(mask.height),
      rim_(mask.visible.size(), 0),
      bridge_lines_(std::move(bridge_lines)),
      margin_(margin),
      reach_(reach) {
  auto visible = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width_ && y < height_ &&
           mask.visible[std::size_t(y) * width_ + x] != 0;
  };
  for (int y = mask.y0; y < mask.y1; ++y) {
    for (int x = mask.x0; x < mask.x1; ++x) {
      if (!visible(x, y)) continue;
      if (visible(x - 1, y) && visible(x + 1, y) && visible(x, y - 1) && visible(x, y + 1))
        continue;
      rim_[std::size_t(y) * width_ + x] = 1;
      rim_list_.push_back({x, y});
    }
  }
}

template <typename Visit>
bool CageBounds::all_rim_in(double x0, double y0, double x1, double y1, Visit visit) const {
  const int ix0 = std::max(0, int(std::floor(x0)) - 1), iy0 = std::max(0, int(std::floor(y0)) - 1);
  const int ix1 = std::min(width_ - 1, int(std::floor(x1)) + 1);
  const int iy1 = std::min(height_ - 1, int(std::floor(y1)) + 1);
  if (ix0 > ix1 || iy0 > iy1) return true;
  if (double(ix1 - ix0 + 1) * double(iy1 - iy0 + 1) > double(rim_list_.size())) {
    for (const auto& [x, y] : rim_list_) {
      if (x >= ix0 && x <= ix1 && y >= iy0 && y <= iy1 && !visit(x, y)) return false;
    }
    return true;
  }
  for (int y = iy0; y <= iy1; ++y) {
    for (int x = ix0; x <= ix1; ++x) {
      if (rim_[std::size_t(y) * width_ + x] && !visit(x, y)) return false;
    }
  }
  return true;
}

bool CageBounds::clear(Vec2 a, Vec2 b) const {
  auto keeps_margin = [&](double d) { return d >= margin_ && d > 0.0; };
  for (const auto& [c, d] : bridge_lines_) {
    if (!keeps_margin(segment_distance(a, b, c, d))) return false;
  }
  const double r = margin_;
  return all_rim_in(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::max(a.x, b.x) + r,
                    std::max(a.y, b.y) + r,
                    [&](int x, int y) { return keeps_margin(segment_pixel_distance(a, b, x, y)); });
}

double CageBounds::nearest(Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [c, d] : bridge_lines_) {
    best = std::min(best, distance_to_segment(p, c, d) - kBridgeSlack);
  }
  const double r = std::min(best, reach_);
  all_rim_in(p.x - r, p.y - r, p.x + r, p.y + r, [&](int x, int y) {
    best = std::min(best, pixel_distance(p, x, y));
    return true;
  });
  return best;
}

bool CageBounds::close(Vec2 a, Vec2 b) const {
  // The distance to the nearest obstacle is 1-Lipschitz: a point at distance d certifies
  // everything within reach − d of it. Too near the reach to certify in few steps: refused.
  constexpr double kLeast = 1.0 / 256;
  const double total = length(b - a);
  for (double along = 0.0;;) {
    const Vec2 p = total > 0.0 ? a + (along / total) * (b - a) : a;
    const double slack = reach_ - nearest(p);
    if (slack < kLeast) return false;
    along += slack;
    if (along >= total) return true;
  }
}

bool CageBounds::encloses_no_pixel(std::span<const Vec2> loop) const {
  double x0 = loop[0].x, y0 = loop[0].y, x1 = x0, y1 = y0;
  for (const Vec2& p : loop) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  return all_rim_in(x0, y0, x1, y1, [&](int x, int y) {
    return !point_in_polygon(loop, {x + 0.5, y + 0.5});
  });
}

// The lattice points within max(1, min_edge / 2) px of m on each axis, nearest first (ties in
// row order): where a short edge's two ends may become one.
std::vector<Vec2> points_near(Vec2 m, double lattice, double min_edge) {
  const int spread = int(std::ceil(std::max(1.0, min_edge / 2) / lattice));
  const Vec2 snapped{std::round(m.x / lattice), std::round(m.y / lattice)};
  std::vector<std::pair<double, Vec2>> near;
  for (int dy = -spread; dy <= spread; ++dy) {
    for (int dx = -spread; dx <= spread; ++dx) {
      const Vec2 p{(snapped.x + dx) * lattice, (snapped.y + dy) * lattice};
      near.push_back({dot(p - m, p - m), p});
    }
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> points;
  for (const auto& [d2, p] : near) points.push_back(p);
  return points;
}

void merge_short_edges(std::vector<Vec2>& cage, const CageBounds& bounds, double min_edge,
                       double lattice) {
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < cage.size();) {
      const std::size_t j = (i + 1) % cage.size();
      const Vec2 u = cage[i], v = cage[j];
      bool fixed = false;
      if (length(v - u) < min_edge) {
        fixed = try_replace(cage, j, 1, std::nullopt, bounds) ||
                try_replace(cage, i, 1, std::nullopt, bounds);
        if (!fixed) {
          for (const Vec2& p : points_near(0.5 * (u + v), lattice, min_edge)) {
            if ((fixed = try_replace(cage, i, 2, p, bounds))) break;
          }
        }
      }
      if (fixed) {
        changed = true;  // the same i again: its edge is a new one
      } else {
        ++i;
      }
    }
  }
}

void start_at_top_left(std::vector<Vec2>& cage) {
  const auto first = std::min_element(cage.begin(), cage.end(), [](Vec2 a, Vec2 b) {
    return a.y < b.y || (a.y == b.y && a.x < b.x);
  });
  std::rotate(cage.begin(), first, cage.end());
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
