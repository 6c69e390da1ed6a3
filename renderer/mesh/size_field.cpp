#include "renderer/mesh/size_field.h"

#include "core/cancel.h"
#include "core/geometry.h"
#include "core/memory_policy.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/mesh/refinement_criterion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace morphox::mesh_detail {
namespace {

// A uniform bucket grid over [lo, hi] with about `cell` sized cells (at most 512² cells).
struct GridShape {
  Vec2 origin;
  double cell;
  int columns, rows;
};

GridShape grid_shape(Vec2 lo, Vec2 hi, double cell) {
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
  cell = std::max(cell, extent / 512.0);
  return {lo, cell, std::max(1, int(std::ceil((hi.x - lo.x) / cell)) + 1),
          std::max(1, int(std::ceil((hi.y - lo.y) / cell)) + 1)};
}

// Fills cell_start / cell_items (CSR) from per-item boxes [lo, hi].
void fill_grid(const GridShape& g, const std::vector<std::pair<Vec2, Vec2>>& boxes,
               std::vector<int>& cell_start, std::vector<int>& cell_items) {
  const int cells = g.columns * g.rows;
  std::vector<int> count(cells + 1, 0);
  auto range = [&](const std::pair<Vec2, Vec2>& box, auto&& visit) {
    const int x0 =
        std::clamp(int(std::floor((box.first.x - g.origin.x) / g.cell)), 0, g.columns - 1);
    const int x1 =
        std::clamp(int(std::floor((box.second.x - g.origin.x) / g.cell)), 0, g.columns - 1);
    const int y0 = std::clamp(int(std::floor((box.first.y - g.origin.y) / g.cell)), 0, g.rows - 1);
    const int y1 = std::clamp(int(std::floor((box.second.y - g.origin.y) / g.cell)), 0, g.rows - 1);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) visit(y * g.columns + x);
    }
  };
  for (const auto& box : boxes) range(box, [&](int c) { ++count[c + 1]; });
  for (int c = 0; c < cells; ++c) count[c + 1] += count[c];
  cell_start = count;
  cell_items.assign(count[cells], 0);
  for (int item = 0; item < int(boxes.size()); ++item) {
    range(boxes[item], [&](int c) { cell_items[count[c]++] = item; });
  }
}

int cell_of(const GridShape& g, Vec2 p) {
  const int x = std::clamp(int(std::floor((p.x - g.origin.x) / g.cell)), 0, g.columns - 1);
  const int y = std::clamp(int(std::floor((p.y - g.origin.y) / g.cell)), 0, g.rows - 1);
  return y * g.columns + x;
}

}  // namespace

SizeField::SizeField(std::span<const Vec2> cage, const MeshOptions& options,
                     const RefinementCriterion& criterion, Vec2 domain_lo, Vec2 domain_hi) {
  spacing_ = options.spacing;
  floor_ = std::min(options.min_spacing, spacing_);
  near_ = std::max(spacing_ / 4.0, floor_);
  near_radius_ = 2.0 * spacing_;
  reflex_floor_ = std::max(spacing_ / 16.0, floor_);
  error_driven_ = bool(options.coordinates);
  graded_ = options.grade_singular_vertices;

  const double orientation = signed_area(cage) > 0.0 ? 1.0 : -1.0;
  const std::size_t n = cage.size();
  // Interior angle: π minus the turning angle measured in the cage's own orientation.
  auto interior_angle = [&](std::size_t i) {
    const Vec2 e_in = cage[i] - cage[(i + n - 1) % n];
    const Vec2 e_out = cage[(i + 1) % n] - cage[i];
    return std::numbers::pi - orientation * std::atan2(cross(e_in, e_out), dot(e_in, e_out));
  };
  auto shorter_edge = [&](std::size_t i) {
    return std::min(length(cage[i] - cage[(i + n - 1) % n]), length(cage[(i + 1) % n] - cage[i]));
  };
  const bool skip_sharp = error_driven_ && graded_ && !options.check_sharp_vertices;
  if (skip_sharp) {
    for (std::size_t i = 0; i < n; ++i) {
      if (interior_angle(i) <= kSmoothAngle) {
        unchecked_.push_back({cage[i], kSmoothReach * shorter_edge(i)});
      }
    }
  }
  interior_only_ = !options.include_exterior;
  if (error_driven_) build_hessian_grid(cage, criterion, options.cancel, domain_lo, domain_hi);

  for (std::size_t i = 0; i < n; ++i) {
    if (i % 1024 == 0) throw_if_cancelled(options.cancel);
    const Vec2 e_in = cage[i] - cage[(i + n - 1) % n];
    const Vec2 e_out = cage[(i + 1) % n] - cage[i];
    const double theta = interior_angle(i);
    Source s;
    s.position = cage[i];
    // error_scale 0: no criterion term at this vertex (skipped sharp vertex, or no pose
    // bends the cage here).
    if (error_driven_ && !(skip_sharp && theta <= kSmoothAngle)) {
      const double shorter = std::min(length(e_in), length(e_out));
      s.error_scale = kErrorScale * std::sqrt(criterion.vertex_tolerance[i] * shorter);
      s.error_reach = criterion.positions ? shorter : std::numeric_limits<double>::infinity();
    }
    const bool reflex = theta > std::numbers::pi + 1e-9;
    if (options.grade_singular_vertices && reflex)
      s.reflex_exponent = 1.0 - std::numbers::pi / theta;
    // Singular (λ = π/θ < 2): reflex and obtuse convex vertices, straight ones included.
    if (options.grade_singular_vertices && theta > 0.5 * std::numbers::pi + 1e-9) {
      const double lambda = std::numbers::pi / theta;
      const double shorter = std::min(length(e_in), length(e_out));
      s.singular_exponent = 1.0 - 0.5 * lambda;
      s.singular_reach = shorter;
      const double strength = std::max(lambda * std::abs(1.0 - lambda), kStraightFloor);
      s.singular_scale = kSingularScale * std::sqrt(options.tolerance / strength) *
                         std::pow(shorter, 1.0 - s.singular_exponent);
    }
    // Smallest d with size_from(s, d) ≥ spacing, by doubling then bisection (monotone).
    double hi = std::max(spacing_, 1.0);
    while (size_from(s, hi) < spacing_ && hi < 1e12) hi *= 2.0;
    double lo = 0.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (size_from(s, mid) < spacing_ ? lo : hi) = mid;
    }
    s.reach = hi;
    sources_.push_back(s);
  }

  double reach = 0.0;
  for (const Source& s : sources_) reach = std::max(reach, s.reach);
  const GridShape g = grid_shape(domain_lo, domain_hi, std::max(2.0 * spacing_, reach / 4.0));
  origin_ = g.origin;
  cell_ = g.cell;
  columns_ = g.columns;
  rows_ = g.rows;
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (const Source& s : sources_) {
    boxes.push_back({s.position - Vec2{s.reach, s.reach}, s.position + Vec2{s.reach, s.reach}});
  }
  fill_grid(g, boxes, cell_start_, cell_items_);
}

double SizeField::size_from(const Source& s, double d) const {
  double h;
  h = near_ + kGrade * std::max(0.0, d - near_radius_);
  // With a coordinate criterion the error decides alone, except for the harmonic FEM
  // (grade_singular_vertices): its singularities at the vertices are not mean value
  // coordinates', so it keeps the plain grading too.
  if (error_driven_ && graded_) {
    if (s.error_scale > 0.0) h = std::min(h, s.error_scale * std::sqrt(d));  // 0: unchecked
  } else if (error_driven_) {
    const double r = std::min(d, s.error_reach);
    h = s.error_scale > 0.0 ? s.error_scale * std::sqrt(r) + kGrade * (d - r) : spacing_;
  }
  if (s.reflex_exponent > 0.0 && d < near_radius_) {
    h = std::min(h, std::max(reflex_floor_, near_ * std::pow(d / near_radius_, s.reflex_exponent)));
  }
  if (s.singular_exponent > 0.0) {
    // Beyond ℓ the r^λ term no longer dominates: grow from its size at ℓ instead. Down to the
    // floor: the error next to the vertex is ∝ (h/ℓ)^λ, so a coarser floor pollutes everything.
    const double r = std::min(d, s.singular_reach);
    const double singular = s.singular_scale * std::pow(r, s.singular_exponent) + kGrade * (d - r);
    h = std::min(h, std::min(std::max(floor_, singular), floor_ + kGrade * d));
  }
  // Lipschitz bound kGrade from the size at the vertex.
  if (!error_driven_) {
    const double at_vertex = s.reflex_exponent > 0.0 ? reflex_floor_ : near_;
    h = std::min(h, at_vertex + kGrade * d);
  }
  return std::clamp(h, floor_, spacing_);
}

void SizeField::build_hessian_grid(std::span<const Vec2> cage, const RefinementCriterion& criterion,
                                   const std::atomic<bool>* cancel, Vec2 lo, Vec2 hi) {
  const double area = std::max((hi.x - lo.x) * (hi.y - lo.y), 1e-9);
  const double g = std::max(0.5 * spacing_, std::sqrt(area / 250000.0));
  const int columns = int(std::ceil((hi.x - lo.x) / g)) + 1;
  const int rows = int(std::ceil((hi.y - lo.y) / g)) + 1;
  hessian_origin_ = lo;
  hessian_cell_ = g;
  hessian_columns_ = columns;
  hessian_rows_ = rows;
  const std::size_t n = std::size_t(criterion.count);
  const std::size_t nodes = std::size_t(columns) * rows;
  auto node_position = [&](int x, int y) { return Vec2{lo.x + g * x, lo.y + g * y}; };
  // Each node evaluates the criterion, O(cage size): blocks of a few milliseconds between two
  // polls of `cancel`, whatever the cage (the values do not depend on the blocking).
  const std::size_t nodes_per_block = std::clamp<std::size_t>(
      (std::size_t(1) << 18) / std::max<std::size_t>(cage.size(), 1), 1, 256);
  std::vector<double> c = huge_page_vector<double>(nodes * n);
  parallel_for_blocks(
      0, nodes, nodes_per_block,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          criterion.values(node_position(int(k % columns), int(k / columns)),
                           std::span<double>(c.data() + k * n, n));
        }
      },
      cancel);
  // Coordinates are only C⁰ across cage edges: no stencil may straddle one.
  const EdgeDistance edge_distance(cage, 1.5 * g);
  hessian_h_.assign(nodes, spacing_);
  const double g2 = g * g;
  parallel_for_blocks(
      0, nodes, nodes_per_block,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const int x = int(k % columns), y = int(k / columns);
          if (x == 0 || y == 0 || x == columns - 1 || y == rows - 1) continue;
          if (edge_distance.at(node_position(x, y)) < 1.45 * g) continue;
          if (!coordinate_check_at(node_position(x, y))) continue;
          // Pose maps of a cage-interior mesh: the map outside the cage is never drawn, and its
          // Hessians there (mean value coordinates of a non-convex cage outside it) are huge —
          // through the grading sweep they would shrink the sizes inside.
          if (criterion.positions && interior_only_ &&
              !point_in_polygon(cage, node_position(x, y))) {
            continue;
          }
          const double* m = c.data() + k * n;
          const double* l = m - n;
          const double* r = m + n;
          const double* u = m - columns * n;
          const double* d = m + columns * n;
          const double* ul = u - n;
          const double* ur = u + n;
          const double* dl = d - n;
          const double* dr = d + n;
          // Coordinates: Σ_i ρ(∇²c_i); pose maps: max_p ρ(∇²F_p,x) + ρ(∇²F_p,y).
          double total = 0.0, pair = 0.0;
          for (std::size_t i = 0; i < n; ++i) {
            const double hxx = (l[i] + r[i] - 2.0 * m[i]) / g2;
            const double hyy = (u[i] + d[i] - 2.0 * m[i]) / g2;
            const double hxy = (dr[i] + ul[i] - ur[i] - dl[i]) / (4.0 * g2);
            const double mean = 0.5 * (hxx + hyy);
            const double half = std::hypot(0.5 * (hxx - hyy), hxy);
            const double radius = std::abs(mean) + half;  // spectral radius of the 2×2 Hessian
            if (!criterion.positions) {
              total += radius;
            } else if (i % 2 == 0) {
              pair = radius;
            } else {
              total = std::max(total, pair + radius);
            }
          }
          const double safety = criterion.positions ? kMapSafety : kSafety;
          if (total > 0.0) {
            hessian_h_[k] = std::clamp(std::sqrt(8.0 * criterion.tolerance / (safety * total)),
                                       floor_, spacing_);
          }
        }
      },
      cancel);
  // Lipschitz (kGrade) in both directions: forward and backward chamfer sweeps.
  const double straight = kGrade * g, diagonal = kGrade * g * std::sqrt(2.0);
  auto at = [&](int x, int y) -> double& { return hessian_h_[std::size_t(y) * columns + x]; };
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < columns; ++x) {
      double& h = at(x, y);
      if (x > 0) h = std::min(h, at(x - 1, y) + straight);
      if (y > 0) {
        h = std::min(h, at(x, y - 1) + straight);
        if (x > 0) h = std::min(h, at(x - 1, y - 1) + diagonal);
        if (x + 1 < columns) h = std::min(h, at(x + 1, y - 1) + diagonal);
      }
    }
  }
  for (int y = rows - 1; y >= 0; --y) {
    for (int x = columns - 1; x >= 0; --x) {
      double& h = at(x, y);
      if (x + 1 < columns) h = std::min(h, at(x + 1, y) + straight);
      if (y + 1 < rows) {
        h = std::min(h, at(x, y + 1) + straight);
        if (x + 1 < columns) h = std::min(h, at(x + 1, y + 1) + diagonal);
        if (x > 0) h = std::min(h, at(x - 1, y + 1) + diagonal);
      }
    }
  }
}

double SizeField::hessian_size(Vec2 p) const {
  const double fx =
      std::clamp((p.x - hessian_origin_.x) / hessian_cell_, 0.0, double(hessian_columns_ - 1));
  const double fy =
      std::clamp((p.y - hessian_origin_.y) / hessian_cell_, 0.0, double(hessian_rows_ - 1));
  const int x = std::min(int(fx), hessian_columns_ - 2 < 0 ? 0 : hessian_columns_ - 2);
  const int y = std::min(int(fy), hessian_rows_ - 2 < 0 ? 0 : hessian_rows_ - 2);
  const double tx = fx - x, ty = fy - y;
  auto h = [&](int i, int j) {
    i = std::min(i, hessian_columns_ - 1);
    j = std::min(j, hessian_rows_ - 1);
    return hessian_h_[std::size_t(j) * hessian_columns_ + i];
  };
  return (1 - ty) * ((1 - tx) * h(x, y) + tx * h(x + 1, y)) +
         ty * ((1 - tx) * h(x, y + 1) + tx * h(x + 1, y + 1));
}

double SizeField::at(Vec2 p) const {
  const GridShape g{origin_, cell_, columns_, rows_};
  const int c = cell_of(g, p);
  double h = hessian_h_.empty() ? spacing_ : hessian_size(p);
  for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const Source& s = sources_[cell_items_[k]];
    const Vec2 d = p - s.position;
    const double d2 = dot(d, d);
    if (d2 >= s.reach * s.reach) continue;
    h = std::min(h, size_from(s, std::sqrt(d2)));
  }
  return h;
}

bool SizeField::coordinate_check_at(Vec2 p) const {
  for (const Disk& disk : unchecked_) {
    const Vec2 d = p - disk.centre;
    if (dot(d, d) < disk.radius * disk.radius) return false;
  }
  return true;
}

EdgeDistance::EdgeDistance(std::span<const Vec2> cage, double range, Sites sites)
    : cage_(cage.begin(), cage.end()), range_(range), vertices_(sites == Sites::vertices) {
  auto [lo, hi] = bounding_box(cage);
  lo -= Vec2{range, range};
  hi += Vec2{range, range};
  const GridShape g = grid_shape(lo, hi, std::max(range, 1e-9) * 2.0);
  origin_ = g.origin;
  cell_ = g.cell;
  columns_ = g.columns;
  rows_ = g.rows;
  std::vector<std::pair<Vec2, Vec2>> boxes;
  const std::size_t n = cage_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = cage_[i], b = vertices_ ? a : cage_[(i + 1) % n];
    boxes.push_back({Vec2{std::min(a.x, b.x) - range, std::min(a.y, b.y) - range},
                     Vec2{std::max(a.x, b.x) + range, std::max(a.y, b.y) + range}});
  }
  fill_grid(g, boxes, cell_start_, cell_items_);
}

double EdgeDistance::at(Vec2 p) const {
  const GridShape g{origin_, cell_, columns_, rows_};
  if (p.x < origin_.x || p.y < origin_.y || p.x > origin_.x + cell_ * columns_ ||
      p.y > origin_.y + cell_ * rows_) {
    return range_;
  }
  const int c = cell_of(g, p);
  // Squared distances, one square root at the end (std::hypot per site was 4 % of a mesh build).
  double best2 = range_ * range_;
  const std::size_t n = cage_.size();
  for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
    const int i = cell_items_[k];
    const Vec2 d = p - cage_[i];
    best2 =
        std::min(best2, vertices_ ? dot(d, d)
                                  : squared_distance_to_segment(p, cage_[i], cage_[(i + 1) % n]));
  }
  return std::min(range_, std::sqrt(best2));
}

}  // namespace morphox::mesh_detail
