// The float coordinate table: its deformed positions stay inside the stated rounding budget
// 2⁻²⁴ · Σ|c_i| · max|pose_i − rest_i| (coordinate_table.h) of the exact double map, for mean
// value and Green coordinates, and the rest pose comes back exactly.

#include "renderer/deform/coordinate_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/polygon.h"
#include "renderer/coordinates/green.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_maps.h"
#include "renderer/deform/green_map.h"

namespace morphox {
namespace {

std::vector<Vec2> ring(int n, double r) {
  std::vector<Vec2> cage;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double radius = r * (i % 2 == 0 ? 1.05 : 0.95);
    cage.push_back({2000 + radius * std::cos(a), 1100 + radius * std::sin(a)});
  }
  return cage;
}

// Large motion on a 4K-sized plate: the positions are ~4000 px, the displacements ~900 px.
std::vector<Vec2> big_pose(const std::vector<Vec2>& cage) {
  std::vector<Vec2> pose;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const Vec2 v = cage[i];
    pose.push_back({1.2 * v.x - 0.1 * v.y + 300 + 40 * std::sin(0.7 * double(i)),
                    0.15 * v.x + 0.9 * v.y + 500});
  }
  return pose;
}

std::vector<Vec2> sample_points(const std::vector<Vec2>& cage) {
  std::vector<Vec2> points;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 24; ++x) points.push_back({1300 + 60.0 * x, 400 + 60.0 * y});
  }
  points.push_back(cage[3]);  // on the cage
  return points;
}

double largest_displacement(const std::vector<Vec2>& rest, const std::vector<Vec2>& pose) {
  double d = 0.0;
  for (std::size_t i = 0; i < rest.size(); ++i) d = std::max(d, length(pose[i] - rest[i]));
  return d;
}

TEST(CoordinateTable, MeanValueFloatTableStaysInsideItsRoundingBudget) {
  const std::vector<Vec2> cage = ring(256, 700), pose = big_pose(cage);
  const std::vector<Vec2> points = sample_points(cage);
  const CoordinateTable table = build_point_coordinates(CoordinateMethod::mean_value, cage, points);
  EXPECT_EQ(table.bytes(), points.size() * cage.size() * sizeof(float));
  std::vector<Vec2> deformed(points.size()), rest(points.size());
  deform_points(table, cage, pose, deformed);
  deform_points(table, cage, cage, rest);
  const double moved = largest_displacement(cage, pose);
  std::vector<double> c(cage.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    mean_value_coordinates(cage, points[p], c);
    Vec2 exact{0.0, 0.0};
    double total = 0.0;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      exact += c[i] * pose[i];
      total += std::abs(c[i]);
    }
    const double budget = std::ldexp(1.0, -24) * total * moved + 1e-9 * 4000;  // + double round-off
    EXPECT_LE(length(deformed[p] - exact), budget) << p;
    EXPECT_LE(budget, 1e-3);             // far below the 1/256 px snapping grid
    EXPECT_EQ(rest[p], points[p]) << p;  // the rest pose is exact
  }
}

TEST(CoordinateTable, GreenFloatTableStaysInsideItsRoundingBudget) {
  const std::vector<Vec2> cage = ring(128, 700), pose = big_pose(cage);
  // Green reproduces the identity inside the cage only (the map is 0 outside, and frames
  // draw only the interior and the open edges' continuations, which reproduce it too).
  std::vector<Vec2> points;
  for (Vec2 p : sample_points(cage)) {
    if (point_in_polygon(cage, p) && p != cage[3]) points.push_back(p);
  }
  ASSERT_GT(points.size(), 100u);
  const CoordinateTable table = build_point_coordinates(CoordinateMethod::green, cage, points);
  EXPECT_EQ(table.bytes(), 2 * points.size() * cage.size() * sizeof(float));
  std::vector<Vec2> deformed(points.size());
  deform_points(table, cage, pose, deformed);
  std::vector<Vec2> moved_normals(cage.size()), rest_normals(cage.size());
  green_scaled_normals(cage, pose, moved_normals);
  green_scaled_normals(cage, cage, rest_normals);
  const double moved = largest_displacement(cage, pose);
  const double turned = largest_displacement(rest_normals, moved_normals);
  std::vector<double> phi(cage.size()), psi(cage.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    green_coordinates(cage, points[p], phi, psi);
    const Vec2 exact = green_deform(cage, pose, phi, psi);
    double phi_total = 0.0, psi_total = 0.0;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      phi_total += std::abs(phi[i]);
      psi_total += std::abs(psi[i]);
    }
    // φ multiplies the vertex displacements, ψ the change of the scaled edge normals.
    const double budget =
        std::ldexp(1.0, -24) * (phi_total * moved + psi_total * turned) + 1e-9 * 4000;
    EXPECT_LE(budget, 1e-3);
    EXPECT_LE(length(deformed[p] - exact), budget) << p;
  }
}

// The pose-basis form rounds each direction's map to float once: a pose c rebuilt from it errs by
// at most 2⁻²⁴ · Σ_j |c_j| · |M_j(X)| plus the far-field bound (coordinate_table.h), the affine
// part being exact.
TEST(CoordinateTable, MeanValueBasisTableStaysInsideItsRoundingBudget) {
  const std::vector<Vec2> cage = ring(256, 700), pose = big_pose(cage);
  std::vector<Vec2> bend = cage;
  for (std::size_t i = 0; i < bend.size(); i += 5) bend[i] += Vec2{30.0, -20.0};
  const std::vector<Vec2> points = sample_points(cage);
  const std::vector<std::vector<Vec2>> keys = {pose, bend};
  const PoseBasis basis = pose_basis(cage, keys, true);
  ASSERT_EQ(basis.dimension(), 2u);
  const CoordinateTable table =
      build_basis_point_maps(CoordinateMethod::mean_value, basis, cage, points);
  EXPECT_EQ(table.bytes(), points.size() * 2 * 2 * sizeof(float));
  EXPECT_EQ(table.bytes(), coordinate_table_bytes(CoordinateMethod::mean_value, points.size(),
                                                  cage.size(), &basis));
  std::vector<Vec2> blend(cage.size());
  for (std::size_t i = 0; i < cage.size(); ++i) blend[i] = 0.6 * pose[i] + 0.4 * bend[i];
  std::vector<double> c(cage.size());
  for (const std::vector<Vec2>& target : {pose, bend, blend}) {
    const std::optional<PoseDecomposition> d = decompose_pose(basis, cage, target);
    ASSERT_TRUE(d.has_value());
    std::vector<Vec2> deformed(points.size());
    deform_points(table, cage, target, deformed);
    for (std::size_t p = 0; p < points.size(); ++p) {
      mean_value_coordinates(cage, points[p], c);
      Vec2 exact{0.0, 0.0};
      for (std::size_t i = 0; i < cage.size(); ++i) exact += c[i] * target[i];
      // Rounding of each map, plus the far-field expansion's bound (MeanValueMaps) of 10⁻⁶ of
      // each direction's largest vertex move.
      double reach = 0.0, far_field = 0.0;
      for (std::size_t j = 0; j < 2; ++j) {
        reach += std::abs(d->coefficients[j]) *
                 length(Vec2{table.basis_maps[p * 4 + 2 * j], table.basis_maps[p * 4 + 2 * j + 1]});
        double largest = 0.0;
        for (std::size_t i = 0; i < cage.size(); ++i) {
          largest = std::max(largest,
                             std::hypot(basis.direction(j)[2 * i], basis.direction(j)[2 * i + 1]));
        }
        far_field += std::abs(d->coefficients[j]) * MeanValueMaps::kRelativeError * largest;
      }
      const double budget = std::ldexp(1.0, -24) * reach + far_field + 1e-9 * 4000;
      EXPECT_LE(budget, 1e-3);
      EXPECT_LE(length(deformed[p] - exact), budget) << p;
    }
  }
}

TEST(CoordinateTable, SizeEstimateMatchesTheBuiltTable) {
  EXPECT_EQ(coordinate_table_bytes(CoordinateMethod::mean_value, 1000, 64), 1000u * 64 * 4);
  EXPECT_EQ(coordinate_table_bytes(CoordinateMethod::harmonic, 1000, 64), 1000u * 64 * 4);
  EXPECT_EQ(coordinate_table_bytes(CoordinateMethod::green, 1000, 64), 2u * 1000 * 64 * 4);
}

}  // namespace
}  // namespace morphox
