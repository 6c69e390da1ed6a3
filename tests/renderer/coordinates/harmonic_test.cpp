// Harmonic coordinates by P1 FEM on the rest mesh: docs/math.md §6.2 and issue 3's list.

#include "renderer/coordinates/harmonic.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <utility>

#include "core/cancel.h"
#include "core/parallel.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/mesh/triangle_locator.h"
#include "tests/renderer/coordinates/test_cages.h"

namespace morphox {
namespace {

using namespace coordinate_test;

Cage scaled(const Cage& cage, double s) {
  Cage out;
  for (Vec2 v : cage) out.push_back(s * v);
  return out;
}

// Pixel-space cages (the mesher's spacings are in pixels).
std::vector<CageShape> pixel_cages() {
  return {
      {"P7x100", scaled(kP7, 100.0)},
      {"P7x100Reversed", reversed(scaled(kP7, 100.0))},
      {"UShape", scaled({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 40.0)},
      {"PixelStar16", star(8, {400, 300}, 300, 110, 0.3)},
  };
}

RestMesh interior_mesh(const Cage& cage, double spacing) {
  MeshOptions options;
  options.spacing = spacing;
  options.min_spacing = std::min(options.min_spacing, spacing / 4.0);
  return build_rest_mesh(cage, options);
}

TEST(Harmonic, PartitionOfUnityAndLinearReproductionAtEveryNode) {
  for (const CageShape& shape : pixel_cages()) {
    SCOPED_TRACE(shape.name);
    const RestMesh mesh = interior_mesh(shape.cage, 8.0);
    const std::size_t n = shape.cage.size();
    const std::vector<double> h = harmonic_coordinates(mesh, n);
    const double L = bbox_diameter(shape.cage);
    double pu = 0.0, lin = 0.0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      const std::vector<double> row(h.begin() + v * n, h.begin() + (v + 1) * n);
      pu = std::max(pu, std::abs(sum(row) - 1.0));
      lin = std::max(lin, length(combine(shape.cage, row) - mesh.vertices[v]));
    }
    EXPECT_LE(pu, 1e-10);
    EXPECT_LE(lin, 1e-9 * L);
    RecordProperty(shape.name + "_pu", scientific(pu));
    RecordProperty(shape.name + "_linear", scientific(lin));
  }
}

TEST(Harmonic, BoundedByZeroAndOne) {
  for (const CageShape& shape : pixel_cages()) {
    SCOPED_TRACE(shape.name);
    const RestMesh mesh = interior_mesh(shape.cage, 6.0);
    const std::vector<double> h = harmonic_coordinates(mesh, shape.cage.size());
    for (double value : h) {
      ASSERT_GE(value, -1e-12);
      ASSERT_LE(value, 1.0 + 1e-12);
    }
  }
}

// The maximum principle rests on this: every interior edge's cotangent weight ≥ 0.
TEST(Harmonic, InteriorCotangentWeightsAreNonNegative) {
  for (const CageShape& shape : pixel_cages()) {
    SCOPED_TRACE(shape.name);
    const RestMesh mesh = interior_mesh(shape.cage, 6.0);
    std::map<std::pair<int, int>, double> weight;
    std::map<std::pair<int, int>, int> sides;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (!mesh.inside_cage[t]) continue;
      const auto& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const int a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
        const Vec2 u = mesh.vertices[a] - mesh.vertices[tri[k]];
        const Vec2 w = mesh.vertices[b] - mesh.vertices[tri[k]];
        const auto key = std::minmax(a, b);
        weight[key] += 0.5 * dot(u, w) / cross(u, w);  // ½ cot of the angle opposite (a, b)
        ++sides[key];
      }
    }
    int interior_edges = 0;
    for (const auto& [edge, w] : weight) {
      if (sides[edge] != 2) continue;  // cage edge
      ++interior_edges;
      ASSERT_GE(w, -1e-12) << edge.first << "-" << edge.second;
    }
    EXPECT_GT(interior_edges, 100);
  }
}

TEST(Harmonic, TriangleCageIsBarycentric) {
  const Cage triangle = {{10, 10}, {190, 30}, {60, 170}};
  const RestMesh mesh = interior_mesh(triangle, 10.0);
  const std::vector<double> h = harmonic_coordinates(mesh, 3);
  const double area = cross(triangle[1] - triangle[0], triangle[2] - triangle[0]);
  double worst = 0.0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec2 p = mesh.vertices[v];
    const double b[3] = {cross(triangle[1] - p, triangle[2] - p) / area,
                         cross(triangle[2] - p, triangle[0] - p) / area,
                         cross(triangle[0] - p, triangle[1] - p) / area};
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(h[v * 3 + i] - b[i]));
  }
  EXPECT_LE(worst, 1e-12);
  RecordProperty("max_error", scientific(worst));
}

// interior_mesh with the tolerance refined along with the spacing (tolerance ∝ spacing²), so
// the tolerance-driven grading at reflex vertices shrinks with the spacing too.
RestMesh refined_mesh(const Cage& cage, double spacing) {
  MeshOptions options;
  options.spacing = spacing;
  options.min_spacing = std::min(options.min_spacing, spacing / 4.0);
  options.tolerance *= (spacing / 8.0) * (spacing / 8.0);
  return build_rest_mesh(cage, options);
}

// Errors against a fine solve fall at least ~linearly (O(h²) away from reflex corners).
TEST(Harmonic, ConvergesWithMeshSpacing) {
  // Large enough that the graded zones around the vertices (radius 2 × spacing) do not fill it.
  const Cage cage = scaled(kP7, 400.0);
  const std::size_t n = cage.size();
  const RestMesh reference_mesh = refined_mesh(cage, 2.0);
  const std::vector<double> reference = harmonic_coordinates(reference_mesh, n);
  const TriangleLocator reference_locator(reference_mesh);
  std::vector<Vec2> samples;
  for (Vec2 p : random_points(cage, 4000, 11)) {
    if (inside(cage, p) && distance_to_boundary(cage, p) > 2.0) samples.push_back(p);
  }
  ASSERT_GT(samples.size(), 300u);
  std::vector<double> errors;
  for (double spacing : {32.0, 16.0, 8.0}) {
    const RestMesh mesh = refined_mesh(cage, spacing);
    const std::vector<double> h = harmonic_coordinates(mesh, n);
    const TriangleLocator locator(mesh);
    double rms = 0.0;
    for (Vec2 p : samples) {
      const std::vector<double> a = evaluate(mesh, locator, h, n, p);
      const std::vector<double> b = evaluate(reference_mesh, reference_locator, reference, n, p);
      for (std::size_t i = 0; i < n; ++i) rms += (a[i] - b[i]) * (a[i] - b[i]);
    }
    errors.push_back(std::sqrt(rms / double(samples.size() * n)));
    RecordProperty("rms_at_" + std::to_string(int(spacing)), scientific(errors.back()));
  }
  EXPECT_LT(errors[1], 0.6 * errors[0]);
  EXPECT_LT(errors[2], 0.6 * errors[1]);
  EXPECT_LT(errors[2], 1e-3);
}

// In a U, the coordinate of the tip of one arm is tiny in the other arm; mean value
// coordinates "see" straight across the gap and are much larger there (docs/math.md §6.2).
TEST(Harmonic, LocalInAUShapedCage) {
  // Arms of width 40 px, 200 px long, 40 px apart; vertex 3 is the right arm's outer tip.
  const Cage u = {{0, 0}, {120, 0}, {120, 240}, {80, 240}, {80, 40}, {40, 40}, {40, 240}, {0, 240}};
  const std::size_t n = u.size();
  const RestMesh mesh = interior_mesh(u, 4.0);
  const std::vector<double> h = harmonic_coordinates(mesh, n);
  const TriangleLocator locator(mesh);
  std::vector<double> mvc(n);
  for (double y : {180.0, 200.0, 220.0}) {
    const Vec2 p{20.0, y};  // in the left arm, near its tip
    const std::vector<double> value = evaluate(mesh, locator, h, n, p);
    mean_value_coordinates(u, p, mvc);
    EXPECT_LT(value[3], 1e-3) << y;
    EXPECT_GT(std::abs(mvc[3]), 10.0 * value[3]) << y;
  }
}

TEST(Harmonic, TwoRightHandSidesEqualCoordinatesTimesPositions) {
  const Cage cage = star(8, {400, 300}, 300, 110, 0.3);
  const std::size_t n = cage.size();
  const RestMesh mesh = interior_mesh(cage, 10.0);
  const HarmonicSolver solver(mesh, n);
  EXPECT_EQ(solver.node_count(), mesh.vertices.size());
  EXPECT_GT(solver.interior_count(), 0u);
  std::vector<double> pose_xy(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    pose_xy[2 * i] = cage[i].x + 30.0 * std::sin(double(i));
    pose_xy[2 * i + 1] = cage[i].y + 20.0 * std::cos(3.0 * double(i));
  }
  const std::vector<double> direct = solver.solve(pose_xy, 2);
  const std::vector<double> h = harmonic_coordinates(mesh, n);
  double worst = 0.0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    double x = 0.0, y = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      x += h[v * n + i] * pose_xy[2 * i];
      y += h[v * n + i] * pose_xy[2 * i + 1];
    }
    worst = std::max({worst, std::abs(x - direct[2 * v]), std::abs(y - direct[2 * v + 1])});
  }
  EXPECT_LE(worst, 1e-9);
}

// The right-hand sides go through the factors in blocks (one per thread, up to 32 wide):
// a column's values must not depend on which block it is in, nor on the thread count.
TEST(Harmonic, SolveIsIndependentOfBlockingAndThreads) {
  const Cage cage = star(20, {400, 300}, 300, 110, 0.3);  // 40 vertices: two 32-wide blocks
  const std::size_t n = cage.size();
  const RestMesh mesh = interior_mesh(cage, 12.0);
  const HarmonicSolver solver(mesh, n);
  std::vector<double> identity(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) identity[j * n + j] = 1.0;
  const std::vector<double> all = solver.solve(identity, n);
  std::vector<double> serial;
  {
    const ThreadLimit limit(1);
    serial = solver.solve(identity, n);
  }
  EXPECT_EQ(all, serial);
  for (std::size_t j : {std::size_t(0), std::size_t(17), n - 1}) {
    std::vector<double> one(n, 0.0);
    one[j] = 1.0;
    const std::vector<double> column = solver.solve(one, 1);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      ASSERT_EQ(column[v], all[v * n + j]) << "node " << v << ", coordinate " << j;
    }
  }
}

TEST(Harmonic, LagrangeAndEdgeLinearOnTheBoundary) {
  const Cage cage = scaled(kP7, 100.0);
  const std::size_t n = cage.size();
  const RestMesh mesh = interior_mesh(cage, 8.0);
  const std::vector<double> h = harmonic_coordinates(mesh, n);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const CageLocation location = mesh.cage_location[v];
    if (location.edge < 0) continue;
    for (std::size_t i = 0; i < n; ++i) {
      double expected = 0.0;
      if (i == std::size_t(location.edge)) expected = 1.0 - location.t;
      if (i == (std::size_t(location.edge) + 1) % n) expected = location.t;
      ASSERT_EQ(h[v * n + i], expected) << v << " " << i;
    }
  }
}

TEST(Harmonic, PointLocationGivesZerosOutsideAndNodeValuesAtNodes) {
  const Cage cage = scaled(kP7, 100.0);
  const std::size_t n = cage.size();
  const RestMesh mesh = interior_mesh(cage, 8.0);
  const std::vector<double> h = harmonic_coordinates(mesh, n);
  const TriangleLocator locator(mesh);
  EXPECT_EQ(sum(evaluate(mesh, locator, h, n, {300, 100})), 0.0);
  EXPECT_EQ(sum(evaluate(mesh, locator, h, n, {-1e9, 5})), 0.0);
  for (std::size_t v = 0; v < mesh.vertices.size(); v += 7) {
    const std::vector<double> value = evaluate(mesh, locator, h, n, mesh.vertices[v]);
    for (std::size_t i = 0; i < n; ++i) ASSERT_NEAR(value[i], h[v * n + i], 1e-12);
  }
  // Exactly at a cage vertex: the Lagrange property.
  const std::vector<double> at_vertex = evaluate(mesh, locator, h, n, cage[4]);
  EXPECT_NEAR(at_vertex[4], 1.0, 1e-12);
}

TEST(Harmonic, RejectsBadInput) {
  const Cage cage = scaled(kP7, 100.0);
  RestMesh mesh = interior_mesh(cage, 20.0);
  EXPECT_THROW(HarmonicSolver(mesh, 2), std::invalid_argument);
  EXPECT_THROW(HarmonicSolver(mesh, 5), std::invalid_argument);  // edges 5, 6 do not exist
  const HarmonicSolver solver(mesh, cage.size());
  EXPECT_THROW(solver.solve(std::vector<double>(3), 1), std::invalid_argument);
  mesh.cage_location.pop_back();
  EXPECT_THROW(HarmonicSolver(mesh, cage.size()), std::invalid_argument);
}

// HarmonicSolver polls its cancellation flag while it assembles and factorizes and in every
// solve: set, they throw Cancelled; unset, the solves are those of a solver without a flag.
TEST(Harmonic, ACancelFlagStopsTheFactorizationAndTheSolves) {
  const Cage cage = scaled(kP7, 100.0);
  const RestMesh mesh = interior_mesh(cage, 8.0);
  const std::size_t n = cage.size();
  std::atomic<bool> cancel{true};
  EXPECT_THROW(HarmonicSolver(mesh, n, &cancel), Cancelled);
  cancel = false;
  const HarmonicSolver solver(mesh, n, &cancel);
  const std::vector<float> plain = harmonic_coordinates_float(mesh, n);
  EXPECT_EQ(harmonic_coordinates_float(solver), plain);
  cancel = true;
  EXPECT_THROW(harmonic_coordinates_float(solver), Cancelled);
}

}  // namespace
}  // namespace morphox
