#include "renderer/coordinates/mean_value_maps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/ordered_sum.h"
#include "core/vector_clones.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_block.h"
#include "renderer/coordinates/robust_length.h"

namespace morphox {
namespace {

using coordinates_detail::robust_length;

// Cells per side of the domain's longer extent.
constexpr double kCellsAcross = 48.0;
// An edge is near a cell when it comes within kNearReach cell sizes of it: the far sum's
// singularities then lie at least that far outside the cell.
constexpr double kNearReach = 1.5;
// Cells with more near edges than this are split into kSplit × kSplit (once: near lists of
// the children are about kSplit times shorter).
constexpr std::size_t kMostNear = 24;
constexpr int kSplit = 2;

// Chebyshev points of the second kind on [−1, 1] and their barycentric weights.
struct Chebyshev {
  double point[MeanValueMaps::kNodes];
  double weight[MeanValueMaps::kNodes];
  Chebyshev() {
    constexpr int p = MeanValueMaps::kNodes;
    for (int j = 0; j < p; ++j) {
      point[j] = std::cos(std::numbers::pi * double(j) / double(p - 1));
      weight[j] = (j % 2 == 0 ? 1.0 : -1.0) * (j == 0 || j == p - 1 ? 0.5 : 1.0);
    }
  }
};
const Chebyshev kChebyshev;

// The barycentric interpolation weights at u ∈ [−1, 1] (exactly one at a node).
void basis(double u, double* b) {
  constexpr int p = MeanValueMaps::kNodes;
  double total = 0.0;
  for (int j = 0; j < p; ++j) {
    const double d = u - kChebyshev.point[j];
    if (d == 0.0) {
      std::fill(b, b + p, 0.0);
      b[j] = 1.0;
      return;
    }
    b[j] = kChebyshev.weight[j] / d;
    total += b[j];
  }
  for (int j = 0; j < p; ++j) b[j] /= total;
}

// Does segment [a, b] meet the box [lo, hi]? (Liang–Barsky clipping.)
bool segment_meets_box(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  auto clip = [&](double p, double q) {  // p·t ≤ q
    if (p == 0.0) return q >= 0.0;
    const double t = q / p;
    if (p < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    return t0 <= t1;
  };
  return clip(-d.x, a.x - lo.x) && clip(d.x, hi.x - a.x) && clip(-d.y, a.y - lo.y) &&
         clip(d.y, hi.y - a.y);
}

}  // namespace

struct MeanValueMaps::Run {
  std::size_t first, count;  // edges first … first + count − 1
};

struct MeanValueMaps::Cell {
  std::once_flag once;
  std::vector<Run> near;    // edges summed exactly
  std::vector<double> far;  // value-major (W, then N_p x, y per pose), kNodes² nodes each
  // A top-level cell with more than kMostNear near edges is split into kSplit × kSplit
  // children instead (near and far then empty): next to the cage, where the queries are.
  std::unique_ptr<Cell[]> children;
};

MeanValueMaps::MeanValueMaps(std::span<const Vec2> cage, std::span<const std::vector<Vec2>> poses,
                             Vec2 lo, Vec2 hi)
    : cage_(cage.begin(), cage.end()), poses_(poses.size()) {
  const std::size_t n = cage.size();
  if (n < 3) throw std::invalid_argument("MeanValueMaps: the cage needs at least 3 vertices");
  auto finite = [](Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); };
  for (Vec2 v : cage) {
    if (!finite(v)) throw std::invalid_argument("MeanValueMaps: cage vertices must be finite");
  }
  const std::size_t m = 2 * poses_;
  positions_.resize(m * n);
  // Per value v, n + 1 entries (vertex 0 again at the end, like cage_).
  displacement_.resize(m * (n + 1));
  double largest = 0.0;  // displacement
  for (std::size_t p = 0; p < poses_; ++p) {
    if (poses[p].size() != n) throw std::invalid_argument("MeanValueMaps: pose size != cage size");
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 v = poses[p][i];
      if (!finite(v)) throw std::invalid_argument("MeanValueMaps: poses must be finite");
      positions_[(2 * p) * n + i] = v.x;
      positions_[(2 * p + 1) * n + i] = v.y;
      displacement_[(2 * p) * (n + 1) + i] = v.x - cage[i].x;
      displacement_[(2 * p + 1) * (n + 1) + i] = v.y - cage[i].y;
      largest = std::max(largest, length(v - cage[i]));
    }
    displacement_[(2 * p) * (n + 1) + n] = displacement_[(2 * p) * (n + 1)];
    displacement_[(2 * p + 1) * (n + 1) + n] = displacement_[(2 * p + 1) * (n + 1)];
  }
  cage_.push_back(cage[0]);
  if (!(finite(lo) && finite(hi))) throw std::invalid_argument("MeanValueMaps: box not finite");
  far_field_ = n >= kFarFieldFrom;
  if (!far_field_) return;
  error_bound_ = kRelativeError * largest;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
  cell_size_ = extent / kCellsAcross;
  origin_ = {std::min(lo.x, hi.x), std::min(lo.y, hi.y)};
  columns_ = std::max(1, int(std::ceil(std::abs(hi.x - lo.x) / cell_size_)));
  rows_ = std::max(1, int(std::ceil(std::abs(hi.y - lo.y) / cell_size_)));
  cells_ = std::make_unique<Cell[]>(std::size_t(columns_) * std::size_t(rows_));
}

MeanValueMaps::~MeanValueMaps() = default;

namespace {

// Blocks of kBlock edges laid out as arrays so that the compiler vectorises the lengths and
// tangents (as mean_value.cpp's blocked form); the sums stay in edge order.
constexpr std::size_t kBlock = 64;

MORPHOX_VECTOR_CLONES
bool add_run(const Vec2* c, const double* displacement, std::size_t stride, std::size_t m, Vec2 x,
             std::size_t first, std::size_t count, double* sums) {
  double sx[kBlock + 1], sy[kBlock + 1], r[kBlock + 1], t[kBlock], to_i[kBlock], to_j[kBlock];
  long special = 0;
  for (std::size_t base = first; base < first + count; base += kBlock) {
    const std::size_t b = std::min(kBlock, first + count - base);
    // Vertices base … base + b (the cage is stored with vertex 0 repeated at the end).
    for (std::size_t k = 0; k <= b; ++k) {
      sx[k] = c[base + k].x - x.x;
      sy[k] = c[base + k].y - x.y;
    }
    special |= coordinates_detail::edge_tangents(sx, sy, b, r, t);
    for (std::size_t k = 0; k < b; ++k) {
      // Edge base + k's share of w_i = (t_{i−1} + t_i)/r_i at both its ends.
      to_i[k] = t[k] / r[k];
      to_j[k] = t[k] / r[k + 1];
    }
    for (std::size_t k = 0; k < b; ++k) sums[0] += to_i[k] + to_j[k];
    for (std::size_t v = 0; v < m; ++v) {
      const double* d = displacement + v * stride + base;
      double sum = sums[1 + v];
      for (std::size_t k = 0; k < b; ++k) sum += to_i[k] * d[k] + to_j[k] * d[k + 1];
      sums[1 + v] = sum;
    }
  }
  return special == 0;
}

}  // namespace

bool MeanValueMaps::add_edge_terms(Vec2 x, std::span<const Run> runs,
                                   std::span<double> sums) const {
  const std::size_t m = 2 * poses_;
  for (const Run& run : runs) {
    if (!add_run(cage_.data(), displacement_.data(), cage_.size(), m, x, run.first, run.count,
                 sums.data())) {
      return false;
    }
  }
  return true;
}

void MeanValueMaps::fill(Cell& c, Vec2 lo, double size, bool may_split) const {
  const Vec2 hi = lo + Vec2{size, size};
  const Vec2 reach{kNearReach * size, kNearReach * size};
  const std::size_t n = edges(), m = 2 * poses_;
  std::vector<Run> far_edges;
  std::size_t near_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool near = segment_meets_box(cage_[i], cage_[i + 1], lo - reach, hi + reach);
    near_count += near ? 1 : 0;
    std::vector<Run>& runs = near ? c.near : far_edges;
    if (!runs.empty() && runs.back().first + runs.back().count == i) {
      ++runs.back().count;
    } else {
      runs.push_back({i, 1});
    }
  }
  if (may_split && near_count > kMostNear) {
    c.near.clear();
    c.children = std::make_unique<Cell[]>(kSplit * kSplit);
    return;
  }
  constexpr int p = kNodes;
  c.far.assign(std::size_t(p * p) * (1 + m), 0.0);
  const Vec2 centre = 0.5 * (lo + hi);
  const double half = 0.5 * size;
  std::vector<double> node_sums(1 + m);
  for (int jy = 0; jy < p; ++jy) {
    for (int jx = 0; jx < p; ++jx) {
      const Vec2 node = centre + half * Vec2{kChebyshev.point[jx], kChebyshev.point[jy]};
      // Far edges are ≥ kNearReach cell sizes from every node: never a boundary case.
      std::fill(node_sums.begin(), node_sums.end(), 0.0);
      add_edge_terms(node, far_edges, node_sums);
      // Value-major: each value's p² node values are contiguous (one dot product per value).
      for (std::size_t k = 0; k <= m; ++k)
        c.far[k * p * p + std::size_t(jy * p + jx)] = node_sums[k];
    }
  }
}

const MeanValueMaps::Cell& MeanValueMaps::leaf(double gx, double gy, double& u, double& v) const {
  const int column = std::min(int(gx), columns_ - 1), row = std::min(int(gy), rows_ - 1);
  Cell& top = cells_[std::size_t(row) * std::size_t(columns_) + std::size_t(column)];
  const Vec2 lo{origin_.x + cell_size_ * column, origin_.y + cell_size_ * row};
  std::call_once(top.once, [&] { fill(top, lo, cell_size_, true); });
  double fx = gx - column, fy = gy - row;  // in [0, 1] within the cell
  if (!top.children) {
    u = fx;
    v = fy;
    return top;
  }
  const int sx = std::min(int(fx * kSplit), kSplit - 1),
            sy = std::min(int(fy * kSplit), kSplit - 1);
  Cell& child = top.children[std::size_t(sy * kSplit + sx)];
  const double size = cell_size_ / kSplit;
  std::call_once(child.once, [&] { fill(child, lo + Vec2{size * sx, size * sy}, size, false); });
  u = fx * kSplit - sx;
  v = fy * kSplit - sy;
  return child;
}

void MeanValueMaps::evaluate_exact(Vec2 x, std::span<double> out) const {
  if (out.size() != values()) throw std::invalid_argument("MeanValueMaps: out.size() != values()");
  const std::size_t n = edges();
  thread_local std::vector<double> lambda;
  lambda.resize(n);
  mean_value_coordinates(std::span<const Vec2>(cage_).first(n), x, lambda);
  const std::span<const double> columns(positions_);
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = ordered_dot(lambda, columns.subspan(k * n, n));
}

void MeanValueMaps::evaluate(Vec2 x, std::span<double> out) const {
  if (!far_field_) return evaluate_exact(x, out);
  if (out.size() != values()) throw std::invalid_argument("MeanValueMaps: out.size() != values()");
  const double gx = (x.x - origin_.x) / cell_size_, gy = (x.y - origin_.y) / cell_size_;
  if (!(gx >= 0.0 && gy >= 0.0 && gx <= columns_ && gy <= rows_)) return evaluate_exact(x, out);
  double u = 0.0, v = 0.0;
  const Cell& c = leaf(gx, gy, u, v);
  const std::size_t m = 2 * poses_;
  // W and N_p: on the stack for up to 48 poses.
  std::array<double, 97> small{};
  thread_local std::vector<double> large;
  if (1 + m > small.size()) large.assign(1 + m, 0.0);
  const std::span<double> sums =
      1 + m > small.size() ? std::span<double>(large) : std::span<double>(small).first(1 + m);
  if (!add_edge_terms(x, c.near, sums)) return evaluate_exact(x, out);
  constexpr int p = kNodes;
  double bx[p], by[p], b[p * p];
  basis(std::clamp(2.0 * u - 1.0, -1.0, 1.0), bx);
  basis(std::clamp(2.0 * v - 1.0, -1.0, 1.0), by);
  for (int jy = 0; jy < p; ++jy) {
    for (int jx = 0; jx < p; ++jx) b[jy * p + jx] = bx[jx] * by[jy];
  }
  const std::span<const double> weights(b, p * p), far(c.far);
  for (std::size_t k = 0; k <= m; ++k)
    sums[k] += ordered_dot(weights, far.subspan(k * p * p, p * p));
  // W = 0 only where mean value coordinates are undefined (outside some non-convex cages):
  // the exact path decides there as it does everywhere else.
  if (!(std::abs(sums[0]) > 0.0) || !std::isfinite(sums[0])) return evaluate_exact(x, out);
  for (std::size_t p2 = 0; p2 < poses_; ++p2) {
    out[2 * p2] = x.x + sums[1 + 2 * p2] / sums[0];
    out[2 * p2 + 1] = x.y + sums[2 + 2 * p2] / sums[0];
  }
}

}  // namespace morphox
