#include "scene/arap_interpolation.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <utility>

#include "core/geometry.h"
#include "core/polygon.h"

namespace morphox {
namespace {

// Angle difference folded into [−π, π].
double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return a - two_pi * std::round(a / two_pi);
}

struct Polar {
  double theta = 0.0;
  double s00 = 1.0, s01 = 0.0, s11 = 1.0;
};

// A = R(θ)·S for A = [[a, b], [c, d]]: θ = atan2(c − b, a + d) maximises tr(R(θ)ᵀA), which
// makes S = R(θ)ᵀA symmetric (docs/math.md §5.3 step 2).
Polar polar_decomposition(double a, double b, double c, double d) {
  Polar p;
  p.theta = std::atan2(c - b, a + d);
  const double cs = std::cos(p.theta), sn = std::sin(p.theta);
  p.s00 = cs * a + sn * c;
  p.s11 = -sn * b + cs * d;
  // The two off-diagonal entries agree up to rounding; average them.
  p.s01 = 0.5 * ((cs * b + sn * d) + (-sn * a + cs * c));
  return p;
}

}  // namespace

std::vector<std::array<int, 3>> ear_clip_triangulation(std::span<const Vec2> polygon) {
  std::vector<std::array<int, 3>> triangles;
  const int n = int(polygon.size());
  if (n < 3) return triangles;
  const double orientation = signed_area(polygon) >= 0.0 ? 1.0 : -1.0;
  const auto [lo, hi] = bounding_box(polygon);
  const Vec2 extent = hi - lo;
  const double eps = 1e-12 * dot(extent, extent);

  std::vector<int> remaining(n);
  std::iota(remaining.begin(), remaining.end(), 0);
  auto turn = [&](int a, int b, int c) {
    return orientation * cross(polygon[b] - polygon[a], polygon[c] - polygon[b]);
  };
  // Closed triangle test: a vertex on the candidate diagonal also blocks the ear.
  auto blocks = [&](int a, int b, int c, int q) {
    const Vec2 p = polygon[q];
    return orientation * cross(polygon[b] - polygon[a], p - polygon[a]) >= -eps &&
           orientation * cross(polygon[c] - polygon[b], p - polygon[b]) >= -eps &&
           orientation * cross(polygon[a] - polygon[c], p - polygon[c]) >= -eps;
  };
  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    std::size_t best = m;
    double best_quality = -1.0;
    std::size_t fallback = 0;
    double fallback_turn = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m; ++i) {
      const int a = remaining[(i + m - 1) % m], b = remaining[i], c = remaining[(i + 1) % m];
      const double t = turn(a, b, c);
      if (t > fallback_turn) {
        fallback_turn = t;
        fallback = i;
      }
      if (t <= eps) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const int q = remaining[j];
        if (q != a && q != b && q != c && blocks(a, b, c, q)) empty = false;
      }
      if (!empty) continue;
      // Prefer well-shaped ears (area over the squared edge lengths): fewer slivers.
      const Vec2 e0 = polygon[b] - polygon[a], e1 = polygon[c] - polygon[b],
                 e2 = polygon[a] - polygon[c];
      const double quality = t / (dot(e0, e0) + dot(e1, e1) + dot(e2, e2));
      if (quality > best_quality) {
        best_quality = quality;
        best = i;
      }
    }
    if (best == m) best = fallback;  // only for inputs that are not simple polygons
    triangles.push_back(
        {remaining[(best + m - 1) % m], remaining[best], remaining[(best + 1) % m]});
    remaining.erase(remaining.begin() + std::ptrdiff_t(best));
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

struct ArapInterpolation::Impl {
  int vertex_count = 0;
  std::vector<std::array<int, 3>> triangles;
  // Per triangle: gradients of the three barycentric functions in rest space and the area
  // (0 for degenerate triangles, which then carry no weight).
  std::vector<std::array<Vec2, 3>> gradients;
  std::vector<double> areas;
  // Normal matrix with vertex 0 pinned (the energy only fixes positions up to a translation).
  Eigen::LLT<Eigen::MatrixXd> solver;
  bool usable = false;
  std::vector<std::vector<double>> key_parameters;
};

ArapInterpolation::ArapInterpolation(std::span<const Vec2> rest,
                                     std::span<const std::vector<Vec2>> key_poses)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const int n = int(rest.size());
  s.vertex_count = n;
  if (n < 3) return;
  for (const auto& pose : key_poses) {
    if (int(pose.size()) != n) return;
  }
  s.triangles = ear_clip_triangulation(rest);
  const std::size_t m = s.triangles.size();
  s.gradients.resize(m);
  s.areas.assign(m, 0.0);

  double scale2 = 0.0;
  for (const Vec2& v : rest) scale2 = std::max(scale2, dot(v - rest[0], v - rest[0]));
  for (std::size_t t = 0; t < m; ++t) {
    const auto [i0, i1, i2] = s.triangles[t];
    const Vec2 e1 = rest[i1] - rest[i0], e2 = rest[i2] - rest[i0];
    const double det = cross(e1, e2);
    if (std::abs(det) <= 1e-12 * scale2) continue;
    // Rows of E_rest⁻¹ (E = [e1 e2]) are ∇φ1 and ∇φ2; the three gradients sum to zero.
    const Vec2 g1{e2.y / det, -e2.x / det};
    const Vec2 g2{-e1.y / det, e1.x / det};
    s.gradients[t] = {-(g1 + g2), g1, g2};
    s.areas[t] = 0.5 * std::abs(det);
  }

  // L_ij = Σ_T |T| ∇φ_i·∇φ_j, the same for the x and the y coordinates.
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t t = 0; t < m; ++t) {
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        normal(s.triangles[t][a], s.triangles[t][b]) +=
            s.areas[t] * dot(s.gradients[t][a], s.gradients[t][b]);
      }
    }
  }
  s.solver.compute(normal.bottomRightCorner(n - 1, n - 1));
  s.usable = s.solver.info() == Eigen::Success;

  // Neighbouring triangles (sharing an edge): the dual graph of a polygon triangulation is a
  // tree, so propagating angle differences along it is the exact least-squares unwrapping.
  std::vector<std::vector<std::size_t>> neighbours(m);
  std::map<std::pair<int, int>, std::size_t> edge_owner;
  for (std::size_t t = 0; t < m; ++t) {
    for (int e = 0; e < 3; ++e) {
      int a = s.triangles[t][e], b = s.triangles[t][(e + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = edge_owner.try_emplace({a, b}, t);
      if (!inserted) {
        neighbours[t].push_back(it->second);
        neighbours[it->second].push_back(t);
      }
    }
  }

  const std::size_t channels = 4 * m + 2;
  for (std::size_t k = 0; k < key_poses.size(); ++k) {
    const std::vector<Vec2>& pose = key_poses[k];
    std::vector<double> p(channels, 0.0);
    std::vector<double> raw(m, 0.0);
    for (std::size_t t = 0; t < m; ++t) {
      double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
      if (s.areas[t] > 0.0) {
        a = b = c = d = 0.0;
        for (int j = 0; j < 3; ++j) {
          const Vec2 v = pose[s.triangles[t][j]];
          const Vec2 g = s.gradients[t][j];
          a += v.x * g.x;
          b += v.x * g.y;
          c += v.y * g.x;
          d += v.y * g.y;
        }
      }
      const Polar polar = polar_decomposition(a, b, c, d);
      raw[t] = polar.theta;
      p[4 * t + 1] = polar.s00;
      p[4 * t + 2] = polar.s01;
      p[4 * t + 3] = polar.s11;
    }
    if (k == 0) {
      // Breadth-first over the dual tree from triangle 0.
      std::vector<bool> seen(m, false);
      std::vector<std::size_t> queue{0};
      if (m > 0) {
        seen[0] = true;
        p[0] = raw[0];
      }
      for (std::size_t q = 0; q < queue.size() && m > 0; ++q) {
        const std::size_t t = queue[q];
        for (std::size_t u : neighbours[t]) {
          if (seen[u]) continue;
          seen[u] = true;
          p[4 * u] = p[4 * t] + wrap_angle(raw[u] - p[4 * t]);
          queue.push_back(u);
        }
      }
    } else {
      const std::vector<double>& before = s.key_parameters[k - 1];
      for (std::size_t t = 0; t < m; ++t) {
        p[4 * t] = before[4 * t] + wrap_angle(raw[t] - before[4 * t]);
      }
    }
    Vec2 anchor{};
    for (const Vec2& v : pose) anchor += v;
    anchor = (1.0 / n) * anchor;
    p[4 * m] = anchor.x;
    p[4 * m + 1] = anchor.y;
    s.key_parameters.push_back(std::move(p));
  }
}

ArapInterpolation::~ArapInterpolation() = default;

bool ArapInterpolation::usable() const {
  return impl_->usable;
}

const std::vector<std::vector<double>>& ArapInterpolation::key_parameters() const {
  return impl_->key_parameters;
}

const std::vector<std::array<int, 3>>& ArapInterpolation::triangles() const {
  return impl_->triangles;
}

std::vector<Vec2> ArapInterpolation::pose_from_parameters(std::span<const double> p) const {
  const Impl& s = *impl_;
  const int n = s.vertex_count;
  const std::size_t m = s.triangles.size();
  std::vector<Vec2> pose(std::size_t(std::max(n, 0)));
  if (!s.usable) return pose;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  for (std::size_t t = 0; t < m; ++t) {
    if (s.areas[t] == 0.0) continue;
    const double cs = std::cos(p[4 * t]), sn = std::sin(p[4 * t]);
    const double s00 = p[4 * t + 1], s01 = p[4 * t + 2], s11 = p[4 * t + 3];
    // Target linear map A = R(θ)·S.
    const double a00 = cs * s00 - sn * s01, a01 = cs * s01 - sn * s11;
    const double a10 = sn * s00 + cs * s01, a11 = sn * s01 + cs * s11;
    for (int j = 0; j < 3; ++j) {
      const Vec2 g = s.gradients[t][j];
      const int v = s.triangles[t][j];
      rhs(v, 0) += s.areas[t] * (g.x * a00 + g.y * a01);
      rhs(v, 1) += s.areas[t] * (g.x * a10 + g.y * a11);
    }
  }
  const Eigen::MatrixXd solved = s.solver.solve(rhs.bottomRows(n - 1));
  Vec2 sum{};
  for (int i = 1; i < n; ++i) {
    pose[i] = {solved(i - 1, 0), solved(i - 1, 1)};
    sum += pose[i];
  }
  // Vertex 0 was pinned at the origin; translate so the vertex average is the anchor.
  const Vec2 shift = Vec2{p[4 * m], p[4 * m + 1]} - (1.0 / n) * sum;
  for (Vec2& v : pose) v += shift;
  return pose;
}

}  // namespace morphox
