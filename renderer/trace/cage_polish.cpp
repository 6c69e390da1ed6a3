// Polishing the traced outline (docs/tracing.md, "How", steps 6-8): CGAL's simplification,
// the containment check, merging short edges under exact bounds, splitting to a count.

#include "renderer/trace/cage_polish.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Modifiable_priority_queue.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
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

// The cage as a ring of nodes for merge_short_edges: the vector it stands for is the ring
// read from `head`, so that positions, and the order in which edges are visited, are those
// of the vector the merges once rebuilt at every step. The edges are kept in a grid of
// buckets (each in every bucket its bounding box touches) so that a new edge is tested for
// crossings against the edges near it only.
class MergeRing {
 public:
  MergeRing(const std::vector<Vec2>& cage, const CageBounds& bounds, double reach)
      : bounds_(bounds) {
    const std::size_t n = cage.size();
    for (std::size_t i = 0; i < n; ++i) add_node(cage[i]);
    for (std::size_t i = 0; i < n; ++i) {
      next_[i] = int((i + 1) % n), prev_[i] = int((i + n - 1) % n);
    }
    size_ = int(n);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Vec2& p : cage) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    // New points stay within `reach` of an edge's midpoint; about one bucket per vertex.
    origin_ = {x0 - reach, y0 - reach};
    const double w = x1 - x0 + 2 * reach, h = y1 - y0 + 2 * reach;
    bucket_ = std::max(1.0, std::sqrt(w * h / double(std::max<std::size_t>(n, 1))));
    columns_ = int(w / bucket_) + 1, rows_ = int(h / bucket_) + 1;
    buckets_.resize(std::size_t(columns_) * std::size_t(rows_));
    for (std::size_t i = 0; i < n; ++i) add_edge(int(i));
  }

  int head() const { return head_; }
  int size() const { return size_; }
  int next(int node) const { return next_[std::size_t(node)]; }
  Vec2 at(int node) const { return points_[std::size_t(node)]; }

  std::vector<Vec2> cage() const {
    std::vector<Vec2> out;
    for (int i = 0, node = head_; i < size_; ++i, node = next(node)) out.push_back(at(node));
    return out;
  }

  // try_replace of `node`, or of `node` and its successor, by `point`: the vertices are
  // replaced if every promise survives (the new edges keep the margin and the reach, meet no
  // other edge and do not fold back, and the region between the old path and the new one
  // holds no visible pixel, so what was inside stays inside). Returns the node now where
  // `node` was, or −1 if nothing changed.
  int try_remove(int node) { return replace(node, 1, std::nullopt); }
  int try_collapse(int node, Vec2 point) { return replace(node, 2, point); }

 private:
  int replace(int first, int count, std::optional<Vec2> point) {
    if (size_ - count + (point ? 1 : 0) < 3) return -1;
    const int last = count == 1 ? first : next(first);
    const int before = prev_[std::size_t(first)], after = next(last);
    std::vector<Vec2> path{at(before)};  // the new path, before → after
    if (point) path.push_back(*point);
    path.push_back(at(after));
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      if (path[k] == path[k + 1] || !bounds_.clear(path[k], path[k + 1]) ||
          !bounds_.close(path[k], path[k + 1])) {
        return -1;
      }
    }
    // The new edges' neighbours in the new cage, and the edges it no longer has.
    const Vec2 ahead = at(next(after)), behind = at(prev_[std::size_t(before)]);
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const Vec2 p = path[k], q = path[k + 1];
      const Vec2 r = k == 0 ? behind : path[k - 1];
      const Vec2 t = k + 2 < path.size() ? path[k + 2] : ahead;
      if (folds(r, p, q) || folds(p, q, t)) return -1;
    }
    // Every old edge from `before` to `after` goes; a new edge is not tested against its
    // neighbours (the edge into `before`, the edge out of `after`, the other new edge).
    const int into_before = edge_[std::size_t(prev_[std::size_t(before)])];
    const int out_of_after = edge_[std::size_t(after)];
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const int skip = k == 0 ? into_before : -2;
      const int skip_after = k + 2 == path.size() ? out_of_after : -2;
      if (meets_an_edge(path[k], path[k + 1], before, last, skip, skip_after)) return -1;
    }
    std::vector<Vec2> loop;  // the old path before → after, then the new one back
    for (int node = before;; node = next(node)) {
      loop.push_back(at(node));
      if (node == after) break;
    }
    if (point) loop.push_back(*point);
    if (!bounds_.encloses_no_pixel(loop)) return -1;
    // Apply: the removed nodes' edges go, the new ones come.
    for (int node = before; node != after; node = next(node))
      dead_[std::size_t(edge_[std::size_t(node)])] = 1;
    const bool head_removed = head_ == first || (count == 2 && head_ == last);
    int result = after;
    if (point) {
      const int p = add_node(*point);
      next_[std::size_t(before)] = p, prev_[std::size_t(p)] = before;
      next_[std::size_t(p)] = after, prev_[std::size_t(after)] = p;
      add_edge(before), add_edge(p);
      result = p;
      // The point takes the first removed vertex's place: it is the head when that was.
      if (head_removed) head_ = head_ == first ? p : after;
    } else {
      next_[std::size_t(before)] = after, prev_[std::size_t(after)] = before;
      add_edge(before);
      if (head_removed) head_ = after;
    }
    size_ -= count - (point ? 1 : 0);
    return result;
  }

  // Whether segment p-q meets a live edge other than those from `before` to past `last`
  // (being replaced) and the two excluded ones.
  bool meets_an_edge(Vec2 p, Vec2 q, int before, int last, int skip, int skip_after) {
    ++stamp_;
    const auto [c0, r0] = bucket_of(std::min(p.x, q.x), std::min(p.y, q.y));
    const auto [c1, r1] = bucket_of(std::max(p.x, q.x), std::max(p.y, q.y));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        for (const int e : buckets_[std::size_t(r) * std::size_t(columns_) + std::size_t(c)]) {
          if (dead_[std::size_t(e)] || seen_[std::size_t(e)] == stamp_) continue;
          seen_[std::size_t(e)] = stamp_;
          if (e == skip || e == skip_after) continue;
          const int from = edge_from_[std::size_t(e)];
          if (replaced(from, before, last)) continue;
          if (segments_meet(p, q, at(from), at(next(from)))) return true;
        }
      }
    }
    return false;
  }

  // The edge from `node` goes in the replacement of before … last.
  bool replaced(int node, int before, int last) const {
    for (int k = before;; k = next(k)) {
      if (k == node) return true;
      if (k == last) return false;
    }
  }

  int add_node(Vec2 p) {
    points_.push_back(p);
    next_.push_back(-1), prev_.push_back(-1), edge_.push_back(-1);
    return int(points_.size()) - 1;
  }

  // Registers the edge from `node` to its successor.
  void add_edge(int node) {
    const int e = int(edge_from_.size());
    edge_from_.push_back(node), dead_.push_back(0), seen_.push_back(0);
    edge_[std::size_t(node)] = e;
    const Vec2 p = at(node), q = at(next(node));
    const auto [c0, r0] = bucket_of(std::min(p.x, q.x), std::min(p.y, q.y));
    const auto [c1, r1] = bucket_of(std::max(p.x, q.x), std::max(p.y, q.y));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        buckets_[std::size_t(r) * std::size_t(columns_) + std::size_t(c)].push_back(e);
      }
    }
  }

  std::pair<int, int> bucket_of(double x, double y) const {
    return {std::clamp(int(std::floor((x - origin_.x) / bucket_)), 0, columns_ - 1),
            std::clamp(int(std::floor((y - origin_.y) / bucket_)), 0, rows_ - 1)};
  }

  const CageBounds& bounds_;
  std::vector<Vec2> points_;
  std::vector<int> next_, prev_, edge_;  // per node; edge_: the edge from it
  std::vector<int> edge_from_;           // per edge
  std::vector<std::uint8_t> dead_;
  std::vector<unsigned> seen_;
  unsigned stamp_ = 0;
  int head_ = 0;
  int size_ = 0;
  Vec2 origin_;
  double bucket_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<std::vector<int>> buckets_;
};

// CGAL's Polyline_simplification_2 with Squared_distance_cost and Stop_above_cost_threshold,
// restated without its constrained triangulation: the same priority queue (CGAL's own, fed
// the same pushes and updates in the same order), the same costs (the same double
// arithmetic), and its removability test in the form it takes for a simple polygon, so that
// the same corners are removed in the same order. The triangulation's test — every
// neighbour of v between u and w lies strictly beyond the line u-w — holds exactly when no
// other corner lies in the closed triangle u-v-w, which a grid of the corners answers.
class Simplification {
 public:
  Simplification(const std::vector<std::array<std::int64_t, 2>>& corners, double threshold)
      : n_(corners.size()), threshold_(threshold) {
    // The closed constraint is corners 0, 1, …, n − 1, 0: index n is corner 0 again, and the
    // two ends are never removed.
    x_.resize(n_ + 1), y_.resize(n_ + 1);
    for (std::size_t i = 0; i <= n_; ++i) {
      x_[i] = double(corners[i % n_][0]), y_[i] = double(corners[i % n_][1]);
    }
    prev_.resize(n_ + 1), next_.resize(n_ + 1), cost_.assign(n_ + 1, 0.0);
    alive_.assign(n_ + 1, 1);
    for (std::size_t i = 0; i <= n_; ++i) prev_[i] = i - 1, next_[i] = i + 1;
    build_grid(corners);
  }

  std::vector<Vec2> run() {
    Queue queue(n_ + 1, Compare{&cost_}, Id{});
    for (std::size_t i = 1; i < n_; ++i) {
      cost_[i] = cost(i);
      queue.push(i);
    }
    while (!queue.empty()) {
      const std::size_t v = queue.top();
      queue.pop();
      if (cost_[v] >= threshold_) break;
      if (!removable(v)) continue;
      const std::size_t u = prev_[v], w = next_[v];
      next_[u] = w, prev_[w] = u, alive_[v] = 0, --alive_count_;
      for (const std::size_t x : {u, w}) {
        if (x == 0 || x == n_) continue;
        cost_[x] = cost(x);
        if (queue.contains(x)) {
          queue.update(x);
        } else {
          queue.push(x);
        }
      }
    }
    std::vector<Vec2> result;
    for (std::size_t i = 0; i != n_; i = next_[i]) result.push_back({x_[i], y_[i]});
    return result;
  }

 private:
  struct Compare {
    const std::vector<double>* cost;
    bool operator()(std::size_t a, std::size_t b) const { return (*cost)[a] < (*cost)[b]; }
  };
  struct Id {
    using category = boost::readable_property_map_tag;
    using value_type = std::size_t;
    using reference = std::size_t;
    using key_type = std::size_t;
    friend std::size_t get(const Id&, std::size_t k) { return k; }
  };
  using Queue = CGAL::Modifiable_priority_queue<std::size_t, Compare, Id>;

  // CGAL's squared distance from point j to segment p-r (Distance_2/Point_2_Segment_2.h, its
  // supporting line from line_from_pointsC2), operation for operation.
  double squared_distance(std::size_t p, std::size_t r, std::size_t j) const {
    const double px = x_[p], py = y_[p], qx = x_[r], qy = y_[r], x = x_[j], y = y_[j];
    const double dx = x - px, dy = y - py, sx = qx - px, sy = qy - py;
    const double d = dx * sx + dy * sy;
    if (d <= 0) return dx * dx + dy * dy;
    const double e = sx * sx + sy * sy;
    if (d > e) return (x - qx) * (x - qx) + (y - qy) * (y - qy);
    double a, b, c;
    if (py == qy) {
      a = 0;
      if (qx > px) {
        b = 1, c = -py;
      } else if (qx == px) {
        b = 0, c = 0;
      } else {
        b = -1, c = py;
      }
    } else if (qx == px) {
      b = 0;
      if (qy > py) {
        a = -1, c = px;
      } else {
        a = 1, c = -px;
      }
    } else {
      a = py - qy;
      b = qx - px;
      c = -px * a - py * b;
    }
    const double n = a * x + b * y + c;
    return n * n / (a * a + b * b);
  }

  // Squared_distance_cost: the largest squared distance from the original corners between
  // q's neighbours to the segment joining them.
  double cost(std::size_t q) const {
    const std::size_t p = prev_[q], r = next_[q];
    double worst = 0.0;
    for (std::size_t j = p + 1; j < r; ++j) worst = std::max(worst, squared_distance(p, r, j));
    return worst;
  }

  int orientation(std::size_t a, std::size_t b, double cx, double cy) const {
    const double v = (x_[b] - x_[a]) * (cy - y_[a]) - (y_[b] - y_[a]) * (cx - x_[a]);
    return (v > 0) - (v < 0);
  }

  bool removable(std::size_t v) const {
    const std::size_t u = prev_[v], w = next_[v];
    const int turn = orientation(u, v, x_[w], y_[w]);
    if (turn == 0) return true;
    if (alive_count_ <= 3) return false;  // u-w is the triangle's third edge
    // Any other live corner in the closed triangle u-v-w, searched band by band of the grid.
    const double ymin = std::min({y_[u], y_[v], y_[w]}), ymax = std::max({y_[u], y_[v], y_[w]});
    const int b0 = cell(ymin - origin_y_, rows_), b1 = cell(ymax - origin_y_, rows_);
    const std::size_t tri[3] = {u, v, w};
    for (int by = b0; by <= b1; ++by) {
      // The triangle's x-extent within the band (its vertices there and its edges' crossings
      // of the band's two lines), widened by a cell against rounding.
      const double ya = origin_y_ + double(by) * kCell, yb = ya + kCell;
      double xmin = 1e300, xmax = -1e300;
      for (int k = 0; k < 3; ++k) {
        const std::size_t a = tri[k], b = tri[(k + 1) % 3];
        if (y_[a] >= ya && y_[a] <= yb) xmin = std::min(xmin, x_[a]), xmax = std::max(xmax, x_[a]);
        for (const double line : {ya, yb}) {
          if ((y_[a] - line) * (y_[b] - line) < 0) {
            const double t = (line - y_[a]) / (y_[b] - y_[a]);
            const double cx = x_[a] + t * (x_[b] - x_[a]);
            xmin = std::min(xmin, cx), xmax = std::max(xmax, cx);
          }
        }
      }
      if (xmin > xmax) continue;
      const int c0 = cell(xmin - 1 - origin_x_, columns_),
                c1 = cell(xmax + 1 - origin_x_, columns_);
      for (int bx = c0; bx <= c1; ++bx) {
        const std::size_t bucket = std::size_t(by) * std::size_t(columns_) + std::size_t(bx);
        for (std::uint32_t k = bucket_start_[bucket]; k < bucket_start_[bucket + 1]; ++k) {
          const std::size_t c = bucket_items_[k];
          // (Corner n is corner 0, the grid's entry for both.)
          if (!alive_[c] || c == u || c == v || c == w || (c == 0 && w == n_)) continue;
          const int o1 = orientation(u, v, x_[c], y_[c]), o2 = orientation(v, w, x_[c], y_[c]);
          const int o3 = orientation(w, u, x_[c], y_[c]);
          if (o1 * turn >= 0 && o2 * turn >= 0 && o3 * turn >= 0) return false;
        }
      }
    }
    return true;
  }

  static constexpr double kCell = 16.0;  // grid cells, in lattice units
  static int cell(double offset, int count) {
    return std::clamp(int(std::floor(offset / kCell)), 0, count - 1);
  }

  void build_grid(const std::vector<std::array<std::int64_t, 2>>& corners) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (std::size_t i = 0; i < n_; ++i) {
      x0 = std::min(x0, x_[i]), y0 = std::min(y0, y_[i]);
      x1 = std::max(x1, x_[i]), y1 = std::max(y1, y_[i]);
    }
    origin_x_ = x0, origin_y_ = y0;
    columns_ = int(std::floor((x1 - x0) / kCell)) + 1;
    rows_ = int(std::floor((y1 - y0) / kCell)) + 1;
    bucket_start_.assign(std::size_t(columns_) * std::size_t(rows_) + 1, 0);
    std::vector<std::uint32_t> bucket_of(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      bucket_of[i] = std::uint32_t(cell(y_[i] - y0, rows_) * columns_ + cell(x_[i] - x0, columns_));
      ++bucket_start_[bucket_of[i] + 1];
    }
    for (std::size_t b = 1; b < bucket_start_.size(); ++b) bucket_start_[b] += bucket_start_[b - 1];
    bucket_items_.resize(n_);
    std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
    for (std::size_t i = 0; i < n_; ++i) bucket_items_[fill[bucket_of[i]]++] = std::uint32_t(i);
    (void)corners;
  }

  std::size_t n_;
  double threshold_;
  std::vector<double> x_, y_, cost_;
  std::vector<std::size_t> prev_, next_;
  std::vector<std::uint8_t> alive_;
  std::size_t alive_count_ = n_;
  double origin_x_ = 0, origin_y_ = 0;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> bucket_start_, bucket_items_;
};

}  // namespace

std::vector<Vec2> simplify(const std::vector<std::array<std::int64_t, 2>>& corners,
                           double distance) {
  const double limit = distance * kFine;
  if (corners.size() <= 3) {
    std::vector<Vec2> result;
    for (const auto& c : corners) result.push_back({double(c[0]), double(c[1])});
    return result;
  }
  return Simplification(corners, limit * limit).run();
}

std::vector<Vec2> simplify_with_cgal(const std::vector<std::array<std::int64_t, 2>>& corners,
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

bool contains_required(const std::vector<Vec2>& cage, const RunGrid& required) {
  // Row by row, the crossings of the edges spanning the row's centre line (edges sorted by
  // their top row, the active ones kept), as the dense check computed them.
  const std::size_t n = cage.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto top = [&](std::size_t i) { return std::min(cage[i].y, cage[(i + 1) % n].y); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return top(a) < top(b) || (top(a) == top(b) && a < b);
  });
  std::vector<std::size_t> active;
  std::vector<double> crossings;
  std::size_t next = 0;
  for (int y = 0; y < required.height; ++y) {
    const double cy = y + 0.5;
    while (next < n && top(order[next]) < cy) active.push_back(order[next++]);
    if (required.row(y).empty()) {
      continue;
    }
    crossings.clear();
    std::size_t keep = 0;
    for (const std::size_t i : active) {
      const Vec2 a = cage[i], b = cage[(i + 1) % n];
      if (std::max(a.y, b.y) < cy) continue;  // passed: dropped
      active[keep++] = i;
      if ((a.y > cy) == (b.y > cy)) continue;
      crossings.push_back(a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x));
    }
    active.resize(keep);
    std::sort(crossings.begin(), crossings.end());
    for (const Run& r : required.row(y)) {
      // Every centre x + 0.5 of the run needs an odd count of crossings below it: at the first
      // centre, and after every crossing within the run.
      auto below = [&](double cx) {
        return std::lower_bound(crossings.begin(), crossings.end(), cx) - crossings.begin();
      };
      if (below(r.begin + 0.5) % 2 == 0) return false;
      for (auto it = std::lower_bound(crossings.begin(), crossings.end(), r.begin + 0.5);
           it != crossings.end() && *it < r.end - 0.5; ++it) {
        const double after = std::floor(*it - 0.5) + 1.5;  // the next centre above it
        if (after < r.end && below(after) % 2 == 0) return false;
      }
    }
  }
  return true;
}

CageBounds::CageBounds(const PixelMask& mask, std::vector<std::array<Vec2, 2>> bridge_lines,
                       double margin, double reach)
    : CageBounds(std::make_shared<const RunGrid>(rim_of(mask.runs)), std::move(bridge_lines),
                 margin, reach) {}

CageBounds::CageBounds(std::shared_ptr<const RunGrid> rim,
                       std::vector<std::array<Vec2, 2>> bridge_lines, double margin, double reach)
    : rim_(std::move(rim)),
      bridge_lines_(std::move(bridge_lines)),
      margin_(margin),
      reach_(reach) {}

template <typename Visit>
bool CageBounds::all_rim_in(double x0, double y0, double x1, double y1, Visit visit) const {
  const int ix0 = std::max(0, int(std::floor(x0)) - 1), iy0 = std::max(0, int(std::floor(y0)) - 1);
  const int ix1 = std::min(rim_->width - 1, int(std::floor(x1)) + 1);
  const int iy1 = std::min(rim_->height - 1, int(std::floor(y1)) + 1);
  for (int y = iy0; y <= iy1; ++y) {
    const auto row = rim_->row(y);
    auto it = run_ending_after(row.begin(), row.end(), ix0);
    for (; it != row.end() && it->begin <= ix1; ++it) {
      for (int x = std::max(it->begin, ix0); x <= std::min(it->end - 1, ix1); ++x) {
        if (!visit(x, y)) return false;
      }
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
  if (cage.size() < 4) return;
  MergeRing ring(cage, bounds, std::max(1.0, min_edge / 2) + 2 * lattice);
  for (bool changed = true; changed;) {
    changed = false;
    // Position i of the cage read from its head; a change that moves the head (a wrap past
    // the last position) ends the sweep, as it ended the loop over the rebuilt vector.
    for (int i = 0, node = ring.head(); i < ring.size();) {
      const int size = ring.size();
      const int j = ring.next(node);
      const Vec2 u = ring.at(node), v = ring.at(j);
      int now = -1;  // the node at position i after a change
      if (length(v - u) < min_edge) {
        if (ring.try_remove(j) >= 0) {
          now = node;
        } else if ((now = ring.try_remove(node)) < 0) {
          for (const Vec2& p : points_near(0.5 * (u + v), lattice, min_edge)) {
            if ((now = ring.try_collapse(node, p)) >= 0) break;
          }
        }
      }
      if (now >= 0) {
        changed = true;  // the same i again: its edge is a new one
        if (i == size - 1) break;
        node = now;
      } else {
        ++i;
        node = j;
      }
    }
  }
  cage = ring.cage();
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
