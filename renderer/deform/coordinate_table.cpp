#include "renderer/deform/coordinate_table.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/affine_fit.h"
#include "core/cancel.h"
#include "core/geometry.h"
#include "core/parallel.h"
#include "renderer/coordinates/green.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_maps.h"
#include "renderer/deform/green_map.h"

namespace morphox {
namespace {

// Points per parallel block when each costs `cage_size` vertex evaluations: at most `most`
// (the blocks' own grain), fewer for large cages, so that a block stays a few milliseconds
// (the cancellation flag is polled per block; each point's row is its own, so the blocking
// does not change any value).
std::size_t points_per_block(std::size_t cage_size, std::size_t most) {
  constexpr std::size_t kVertexEvaluations = std::size_t(1) << 18;
  return std::clamp<std::size_t>(kVertexEvaluations / std::max<std::size_t>(cage_size, 1), 1, most);
}

// Calls use(p, φ, ψ) with the Green coordinates of every point of its branch at its place
// (green_branch_coordinates), in parallel blocks polling `cancel`.
template <typename Use>
void for_each_green_point(std::span<const Vec2> cage, std::span<const Vec2> points,
                          std::span<const CageLocation> locations, std::span<const int> branches,
                          const std::atomic<bool>* cancel, Use&& use) {
  const std::size_t n = cage.size();
  parallel_for_blocks(
      0, points.size(), points_per_block(n, 512),
      [&](std::size_t begin, std::size_t end) {
        std::vector<double> phi(n), psi(n);
        for (std::size_t p = begin; p < end; ++p) {
          green_branch_coordinates(cage, points[p], locations[p], branches[p], phi, psi);
          use(p, phi, psi);
        }
      },
      cancel);
}

}  // namespace

CoordinateTable build_green_point_coordinates(std::span<const Vec2> cage,
                                              std::span<const Vec2> points,
                                              std::span<const CageLocation> locations,
                                              std::span<const int> branches,
                                              const std::atomic<bool>* cancel) {
  if (locations.size() != points.size() || branches.size() != points.size()) {
    throw std::invalid_argument("build_green_point_coordinates: one location and branch per point");
  }
  CoordinateTable table;
  table.method = CoordinateMethod::green;
  table.point_count = points.size();
  table.cage_size = cage.size();
  table.points.assign(points.begin(), points.end());
  const std::size_t n = cage.size();
  fill_polled(table.phi, points.size() * n, 0.0f, cancel);
  fill_polled(table.psi, points.size() * n, 0.0f, cancel);
  table.green_branches.assign(branches.begin(), branches.end());
  for_each_green_point(
      cage, points, locations, branches, cancel,
      [&](std::size_t p, const std::vector<double>& phi, const std::vector<double>& psi) {
        std::copy(phi.begin(), phi.end(), table.phi.begin() + std::ptrdiff_t(p * n));
        std::copy(psi.begin(), psi.end(), table.psi.begin() + std::ptrdiff_t(p * n));
      });
  return table;
}

CoordinateTable build_point_coordinates(CoordinateMethod method, std::span<const Vec2> cage,
                                        std::span<const Vec2> points,
                                        const std::atomic<bool>* cancel) {
  if (method == CoordinateMethod::green) {
    const std::vector<CageLocation> locations(points.size());
    const std::vector<int> branches(points.size(), kGreenInterior);
    return build_green_point_coordinates(cage, points, locations, branches, cancel);
  }
  if (method != CoordinateMethod::mean_value) {
    throw std::invalid_argument(
        "build_point_coordinates: only mean-value and green are evaluated per point");
  }
  CoordinateTable table;
  table.method = method;
  table.point_count = points.size();
  table.cage_size = cage.size();
  table.points.assign(points.begin(), points.end());
  fill_polled(table.phi, points.size() * cage.size(), 0.0f, cancel);
  const std::size_t n = cage.size();
  parallel_for_blocks(
      0, points.size(), points_per_block(n, 1024),
      [&](std::size_t begin, std::size_t end) {
        std::vector<double> c(n);
        for (std::size_t p = begin; p < end; ++p) {
          mean_value_coordinates(cage, points[p], c);
          std::copy(c.begin(), c.end(), table.phi.begin() + std::ptrdiff_t(p * n));
        }
      },
      cancel);
  return table;
}

std::size_t coordinate_table_bytes(CoordinateMethod method, std::size_t points,
                                   std::size_t cage_size, const PoseBasis* basis) {
  if (basis) return points * 2 * basis->dimension() * sizeof(float);
  const std::size_t arrays = method == CoordinateMethod::green ? 2 : 1;
  return arrays * points * cage_size * sizeof(float);
}

namespace {

// s_j n'_j − n_j for every edge: how Green's scaled edge normals move from `rest` to `pose`.
std::vector<Vec2> green_normal_change(std::span<const Vec2> rest, std::span<const Vec2> pose) {
  const std::size_t n = rest.size();
  std::vector<Vec2> rest_normals(n), normals(n);
  green_scaled_normals(rest, rest, rest_normals);
  green_scaled_normals(rest, pose, normals);
  for (std::size_t j = 0; j < n; ++j) normals[j] -= rest_normals[j];
  return normals;
}

// What deform_row needs of one pose: mean value and harmonic coordinates reproduce affine maps
// (Σ c_i = 1, Σ c_i rest_i = X), so the pose's best affine fit A is applied to the points in
// double and the float table only carries the rest, pose_i − A(rest_i): translations, rotations
// and scales come out exact whatever the table's rounding. Green reproduces similarities only,
// so it keeps A = identity and adds the displacements of its scaled edge normals.
struct PoseMotion {
  std::optional<AffineFit> affine;
  std::vector<Vec2> moved, moved_normals;
};

PoseMotion pose_motion(CoordinateMethod method, std::span<const Vec2> rest,
                       std::span<const Vec2> pose) {
  const std::size_t n = rest.size();
  const bool green = method == CoordinateMethod::green;
  PoseMotion motion;
  if (!green) motion.affine = pose_affine_fit(rest, pose);
  motion.moved.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    motion.moved[i] = pose[i] - (motion.affine ? (*motion.affine)(rest[i]) : rest[i]);
  }
  if (green) motion.moved_normals = green_normal_change(rest, pose);
  return motion;
}

// One point of the coordinate form: fit(X) + Σ φ_i moved_i (+ Σ ψ_j moved_normals_j).
Vec2 deform_row(const float* phi, const float* psi, const PoseMotion& motion, Vec2 point) {
  const std::size_t n = motion.moved.size();
  double x = 0.0, y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x += double(phi[i]) * motion.moved[i].x;
    y += double(phi[i]) * motion.moved[i].y;
  }
  if (psi) {
    for (std::size_t j = 0; j < n; ++j) {
      x += double(psi[j]) * motion.moved_normals[j].x;
      y += double(psi[j]) * motion.moved_normals[j].y;
    }
  }
  return (motion.affine ? (*motion.affine)(point) : point) + Vec2{x, y};
}

// Green's scaled edge normals move linearly with the pose: their displacement for the pose
// displacement `d` (2n values).
std::vector<Vec2> green_normal_displacement(std::span<const Vec2> rest, std::span<const double> d) {
  std::vector<Vec2> moved(rest.begin(), rest.end());
  for (std::size_t i = 0; i < moved.size(); ++i) moved[i] += Vec2{d[2 * i], d[2 * i + 1]};
  return green_normal_change(rest, moved);
}

// The mean value maps of the basis's directions through MeanValueMaps (exact near the cage,
// the far field interpolated: docs/math.md §1.7), one direction per "pose" rest + s_j q_j with
// s_j scaling its largest vertex move to 1 px, so the expansion's bound (kRelativeError × the
// largest displacement) is 10⁻⁶ of the direction's own scale.
void fill_mean_value_basis_maps(const PoseBasis& basis, std::span<const Vec2> cage,
                                std::span<const Vec2> points, std::vector<float>& maps,
                                const std::atomic<bool>* cancel) {
  const std::size_t n = cage.size(), d = basis.dimension();
  std::vector<std::vector<Vec2>> poses(d, std::vector<Vec2>(cage.begin(), cage.end()));
  std::vector<double> scale(d, 1.0);
  for (std::size_t j = 0; j < d; ++j) {
    const std::span<const double> q = basis.direction(j);
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      largest = std::max(largest, std::hypot(q[2 * i], q[2 * i + 1]));
    scale[j] = largest > 0.0 ? 1.0 / largest : 1.0;
    for (std::size_t i = 0; i < n; ++i) poses[j][i] += scale[j] * Vec2{q[2 * i], q[2 * i + 1]};
  }
  const Box2 box = bounding_box(points);
  const MeanValueMaps field(cage, poses, box.lo, box.hi);
  parallel_for_blocks(
      0, points.size(), points_per_block(n, 512),
      [&](std::size_t begin, std::size_t end) {
        std::vector<double> values(2 * d);
        for (std::size_t p = begin; p < end; ++p) {
          field.evaluate(points[p], values);
          float* out = maps.data() + p * 2 * d;
          for (std::size_t j = 0; j < d; ++j) {
            out[2 * j] = float((values[2 * j] - points[p].x) / scale[j]);
            out[2 * j + 1] = float((values[2 * j + 1] - points[p].y) / scale[j]);
          }
        }
      },
      cancel);
}

}  // namespace

CoordinateTable build_basis_point_maps(CoordinateMethod method, const PoseBasis& basis,
                                       std::span<const Vec2> cage, std::span<const Vec2> points,
                                       std::span<const CageLocation> locations,
                                       std::span<const int> branches,
                                       const std::atomic<bool>* cancel) {
  const bool green = method == CoordinateMethod::green;
  if (method == CoordinateMethod::harmonic || basis.cage_size != cage.size() ||
      (green && (locations.size() != points.size() || branches.size() != points.size()))) {
    throw std::invalid_argument("build_basis_point_maps: mean value or Green, one basis per cage");
  }
  const std::size_t n = cage.size(), d = basis.dimension();
  CoordinateTable table;
  table.method = method;
  table.point_count = points.size();
  table.cage_size = n;
  table.points.assign(points.begin(), points.end());
  if (green) table.green_branches.assign(branches.begin(), branches.end());
  table.basis = basis;
  fill_polled(table.basis_maps, points.size() * 2 * d, 0.0f, cancel);
  // A rest-only (or affine-only) timeline has no direction: nothing to evaluate.
  if (d == 0 || points.empty()) return table;
  if (!green) {
    fill_mean_value_basis_maps(basis, cage, points, table.basis_maps, cancel);
    return table;
  }
  // Green's normal term per direction, once.
  std::vector<std::vector<Vec2>> normal_moves;
  for (std::size_t j = 0; j < d; ++j) {
    normal_moves.push_back(green_normal_displacement(cage, basis.direction(j)));
  }
  for_each_green_point(
      cage, points, locations, branches, cancel,
      [&](std::size_t p, const std::vector<double>& phi, const std::vector<double>& psi) {
        float* out = table.basis_maps.data() + p * 2 * d;
        for (std::size_t j = 0; j < d; ++j) {
          const std::span<const double> q = basis.direction(j);
          double x = 0.0, y = 0.0;
          for (std::size_t i = 0; i < n; ++i) {
            x += phi[i] * q[2 * i];
            y += phi[i] * q[2 * i + 1];
          }
          for (std::size_t k = 0; k < n; ++k) {
            x += psi[k] * normal_moves[j][k].x;
            y += psi[k] * normal_moves[j][k].y;
          }
          out[2 * j] = float(x);
          out[2 * j + 1] = float(y);
        }
      });
  return table;
}

bool table_renders_pose(const CoordinateTable& table, std::span<const Vec2> rest,
                        std::span<const Vec2> pose) {
  return !table.basis || decompose_pose(*table.basis, rest, pose).has_value();
}

bool try_deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                       std::span<const Vec2> pose, std::span<Vec2> out) {
  const std::size_t n = table.cage_size;
  if (rest.size() != n || pose.size() != n || out.size() != table.point_count ||
      table.points.size() != table.point_count) {
    throw std::invalid_argument("deform_points: sizes do not match the coordinate table");
  }
  if (table.basis) {
    const std::optional<PoseDecomposition> pose_in_basis = decompose_pose(*table.basis, rest, pose);
    if (!pose_in_basis) return false;
    const std::optional<AffineFit>& affine = pose_in_basis->affine;
    const std::vector<double>& c = pose_in_basis->coefficients;
    const std::size_t d = c.size();
    parallel_for_blocks(0, table.point_count, 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        const float* m = table.basis_maps.data() + p * 2 * d;
        double x = 0.0, y = 0.0;
        for (std::size_t j = 0; j < d; ++j) {
          x += c[j] * double(m[2 * j]);
          y += c[j] * double(m[2 * j + 1]);
        }
        const Vec2 base = affine ? (*affine)(table.points[p]) : table.points[p];
        out[p] = base + Vec2{x, y};
      }
    });
    return true;
  }
  const PoseMotion motion = pose_motion(table.method, rest, pose);
  parallel_for_blocks(0, table.point_count, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      out[p] = deform_row(table.phi.data() + p * n,
                          table.psi.empty() ? nullptr : table.psi.data() + p * n, motion,
                          table.points[p]);
    }
  });
  return true;
}

void deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                   std::span<const Vec2> pose, std::span<Vec2> out) {
  if (!try_deform_points(table, rest, pose, out)) {
    throw std::invalid_argument("deform_points: the pose is outside the table's pose basis");
  }
}

void deform_points_directly(const CoordinateTable& table, std::span<const CageLocation> locations,
                            std::span<const Vec2> rest, std::span<const Vec2> pose,
                            std::span<Vec2> out) {
  const std::size_t n = table.cage_size;
  const bool green = table.method == CoordinateMethod::green;
  if (table.method == CoordinateMethod::harmonic || rest.size() != n || pose.size() != n ||
      out.size() != table.point_count || table.points.size() != table.point_count ||
      (green && (locations.size() != table.point_count ||
                 table.green_branches.size() != table.point_count))) {
    throw std::invalid_argument("deform_points_directly: sizes do not match the table");
  }
  const PoseMotion motion = pose_motion(table.method, rest, pose);
  parallel_for_blocks(0, table.point_count, 512, [&](std::size_t begin, std::size_t end) {
    std::vector<double> phi(n), psi(green ? n : 0);
    std::vector<float> phi_row(n), psi_row(green ? n : 0);
    for (std::size_t p = begin; p < end; ++p) {
      if (green) {
        green_branch_coordinates(rest, table.points[p], locations[p], table.green_branches[p], phi,
                                 psi);
      } else {
        mean_value_coordinates(rest, table.points[p], phi);
      }
      // Rounded as the table stores them, so the result is the coordinate table's, bit for bit.
      std::copy(phi.begin(), phi.end(), phi_row.begin());
      std::copy(psi.begin(), psi.end(), psi_row.begin());
      out[p] =
          deform_row(phi_row.data(), green ? psi_row.data() : nullptr, motion, table.points[p]);
    }
  });
}

}  // namespace morphox
