#include "renderer/deform/pose_basis.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

// pose − fit(rest) as 2n values (fit = identity without one).
std::vector<double> displacement(std::span<const Vec2> rest, std::span<const Vec2> pose,
                                 const std::optional<AffineFit>& fit) {
  std::vector<double> d(2 * rest.size());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const Vec2 base = fit ? (*fit)(rest[i]) : rest[i];
    d[2 * i] = pose[i].x - base.x;
    d[2 * i + 1] = pose[i].y - base.y;
  }
  return d;
}

double dot(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += a[k] * b[k];
  return sum;
}

double max_abs(std::span<const double> a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

// Removes from v its components along the basis's directions, in order; returns them.
std::vector<double> project_out(const PoseBasis& basis, std::vector<double>& v) {
  std::vector<double> coefficients(basis.dimension(), 0.0);
  for (std::size_t j = 0; j < basis.dimension(); ++j) {
    const std::span<const double> q = basis.direction(j);
    const double c = dot(q, v);
    coefficients[j] = c;
    for (std::size_t k = 0; k < v.size(); ++k) v[k] -= c * q[k];
  }
  return coefficients;
}

}  // namespace

std::optional<AffineFit> pose_affine_fit(std::span<const Vec2> rest, std::span<const Vec2> pose) {
  if (rest.size() < 3 || std::equal(rest.begin(), rest.end(), pose.begin(),
                                    [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; })) {
    return std::nullopt;
  }
  return fit_affine(rest, pose);
}

PoseBasis pose_basis(std::span<const Vec2> rest, std::span<const Pose> poses, bool remove_affine) {
  PoseBasis basis;
  basis.cage_size = rest.size();
  basis.remove_affine = remove_affine;
  for (const Pose& pose : poses) {
    if (pose.size() != rest.size()) continue;
    std::vector<double> v = displacement(
        rest, pose, remove_affine ? pose_affine_fit(rest, pose) : std::optional<AffineFit>());
    // Twice: one classical pass loses orthogonality when v is nearly in the span.
    project_out(basis, v);
    project_out(basis, v);
    if (max_abs(v) <= kDependentKeyTolerance) continue;
    const double norm = std::sqrt(dot(v, v));
    for (double& value : v) value /= norm;
    basis.directions.insert(basis.directions.end(), v.begin(), v.end());
  }
  return basis;
}

std::optional<PoseDecomposition> decompose_pose(const PoseBasis& basis, std::span<const Vec2> rest,
                                                std::span<const Vec2> pose) {
  if (rest.size() != basis.cage_size || pose.size() != basis.cage_size) return std::nullopt;
  PoseDecomposition result;
  if (basis.remove_affine) result.affine = pose_affine_fit(rest, pose);
  std::vector<double> v = displacement(rest, pose, result.affine);
  result.coefficients = project_out(basis, v);
  // The directions are orthonormal, so one pass finds the coefficients; what is left must be
  // round-off for the pose to be in the span.
  if (max_abs(v) > kPoseSpanTolerance) return std::nullopt;
  return result;
}

std::optional<PoseBasis> table_pose_basis(CoordinateMethod method, std::span<const Vec2> rest,
                                          std::span<const Pose> key_poses) {
  const bool green = method == CoordinateMethod::green;
  PoseBasis basis = pose_basis(rest, key_poses, !green);
  const std::size_t coordinate_values = green ? 2 * rest.size() : rest.size();
  if (2 * basis.dimension() >= coordinate_values) return std::nullopt;
  return basis;
}

}  // namespace morphox
