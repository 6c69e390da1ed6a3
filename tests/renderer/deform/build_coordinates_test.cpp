// The one coordinate-table builder: each method's table has a row per (split) mesh vertex and
// reproduces the rest mesh under the rest pose.

#include "renderer/deform/build_coordinates.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/cancel.h"
#include "renderer/deform/green_map.h"
#include "renderer/deform/pose_basis.h"
#include "renderer/render/prepare.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

CoordinateOptions options_of(const Scene& scene) {
  return {scene.coordinates.method, scene.coordinates.green.open_edges, std::nullopt};
}

using testing::make_scene;

std::vector<Vec2> arrow_cage() {
  return {{10, 12}, {44, 8}, {84, 16}, {72, 38}, {86, 62}, {48, 54}, {30, 64}, {14, 44}};
}

Scene scene_for(CoordinateMethod method, std::vector<int> open_edges = {}) {
  Scene scene = make_scene(arrow_cage(), Exterior::clear);
  scene.coordinates.method = method;
  scene.coordinates.green.open_edges = std::move(open_edges);
  return scene;
}

// Deforms the table's points by the rest pose and returns the largest distance to `points`
// over the points whose rows are not all zero (undrawn Green vertices have zero rows).
double rest_pose_error(const CoordinateTable& table, std::span<const Vec2> cage,
                       std::span<const Vec2> points) {
  std::vector<Vec2> deformed(table.point_count);
  deform_points(table, cage, cage, deformed);
  double worst = 0.0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    double row = 0.0;
    for (std::size_t i = 0; i < table.cage_size; ++i)
      row += std::abs(table.phi[p * cage.size() + i]);
    if (row == 0.0) continue;
    worst = std::max(worst, length(deformed[p] - points[p]));
  }
  return worst;
}

TEST(BuildCoordinates, OptionsComeFromTheSceneSettings) {
  const Scene scene = scene_for(CoordinateMethod::green, {1, 3});
  const CoordinateOptions options = options_of(scene);
  EXPECT_EQ(options.method, CoordinateMethod::green);
  EXPECT_EQ(options.green_open_edges, (std::vector<int>{1, 3}));
}

TEST(BuildCoordinates, MeanValueIsTheClosedFormPerVertex) {
  const Scene scene = scene_for(CoordinateMethod::mean_value);
  const RestMesh mesh = build_rest_mesh(scene.cage, mesh_options_for(scene, 96, 72));
  const std::size_t vertices = mesh.vertices.size();
  const CoordinateTable table = build_coordinates(scene.cage, mesh, options_of(scene));
  EXPECT_EQ(mesh.vertices.size(), vertices);
  const CoordinateTable direct =
      build_point_coordinates(CoordinateMethod::mean_value, scene.cage, mesh.vertices);
  EXPECT_EQ(table.method, CoordinateMethod::mean_value);
  EXPECT_EQ(table.point_count, vertices);
  EXPECT_EQ(table.phi, direct.phi);
  EXPECT_LT(rest_pose_error(table, scene.cage, mesh.vertices), 1e-9);
}

TEST(BuildCoordinates, HarmonicSolvesOnTheMeshItself) {
  const Scene scene = scene_for(CoordinateMethod::harmonic);
  const RestMesh mesh = build_rest_mesh(scene.cage, mesh_options_for(scene, 96, 72));
  const CoordinateTable table = build_coordinates(scene.cage, mesh, options_of(scene));
  const std::size_t n = scene.cage.size();
  EXPECT_EQ(table.method, CoordinateMethod::harmonic);
  ASSERT_EQ(table.point_count, mesh.vertices.size());
  ASSERT_EQ(table.phi.size(), mesh.vertices.size() * n);
  EXPECT_TRUE(table.psi.empty());
  // The first n mesh vertices are the cage vertices: Lagrange property.
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(table.phi[v * n + i], v == i ? 1.0 : 0.0, 1e-9) << v << " " << i;
    }
  }
  EXPECT_LT(rest_pose_error(table, scene.cage, mesh.vertices), 1e-6);
}

TEST(BuildCoordinates, GreenTakesTheMeshSplitPerBranch) {
  const Scene scene = scene_for(CoordinateMethod::green, {1, 3});
  RestMesh mesh = build_rest_mesh(scene.cage, mesh_options_for(scene, 96, 72));
  // Without the split's branches the table cannot be built.
  EXPECT_THROW(build_coordinates(scene.cage, mesh, options_of(scene)), std::invalid_argument);
  const std::vector<int> branches =
      split_green_branches(mesh, scene.cage, scene.coordinates.green.open_edges);
  const RestMesh split = mesh;
  const CoordinateTable table = build_coordinates(scene.cage, mesh, options_of(scene), branches);
  // The mesh is left as it was, and the table has a row per split vertex.
  EXPECT_EQ(mesh.vertices, split.vertices);
  EXPECT_EQ(mesh.triangles, split.triangles);
  EXPECT_EQ(table.method, CoordinateMethod::green);
  ASSERT_EQ(table.point_count, mesh.vertices.size());
  const CoordinateTable direct =
      build_green_point_coordinates(scene.cage, mesh.vertices, mesh.cage_location, branches);
  EXPECT_EQ(table.phi, direct.phi);
  EXPECT_EQ(table.psi, direct.psi);
  // Green coordinates reproduce the identity inside the cage and beyond the open edges.
  EXPECT_LT(rest_pose_error(table, scene.cage, mesh.vertices), 1e-6);
}

// Every method's table polls CoordinateOptions::cancel: set, the build throws Cancelled instead
// of returning a table (the coordinate form and the pose-basis form alike), and the steps it
// announces name what runs: the per-point evaluation, or the harmonic factorization and solve.
TEST(BuildCoordinates, ACancelFlagStopsEveryMethodAndTheStepsAreNamed) {
  for (const CoordinateMethod method :
       {CoordinateMethod::mean_value, CoordinateMethod::green, CoordinateMethod::harmonic}) {
    SCOPED_TRACE(int(method));
    const Scene scene = scene_for(method);
    RestMesh mesh = build_rest_mesh(scene.cage, mesh_options_for(scene, 96, 72));
    const std::vector<int> branches = method == CoordinateMethod::green
                                          ? split_green_branches(mesh, scene.cage, {})
                                          : std::vector<int>{};
    // A basis of one direction (a vertex moved right), for the pose-basis form.
    Pose moved = scene.cage;
    moved[2].x += 5.0;
    for (const bool basis : {false, true}) {
      CoordinateOptions options = options_of(scene);
      if (basis) {
        options.basis =
            pose_basis(scene.cage, std::vector<Pose>{moved}, method != CoordinateMethod::green);
      }
      std::vector<std::string> steps;
      options.on_step = [&](std::string_view step) { steps.emplace_back(step); };
      build_coordinates(scene.cage, mesh, options, branches);
      const std::vector<std::string> expected =
          method == CoordinateMethod::harmonic
              ? std::vector<std::string>{"harmonic ordering", "harmonic factorization",
                                         "harmonic solve"}
              : std::vector<std::string>{"coordinates"};
      EXPECT_EQ(steps, expected);
      std::atomic<bool> cancel{true};
      options.cancel = &cancel;
      EXPECT_THROW(build_coordinates(scene.cage, mesh, options, branches), Cancelled) << basis;
    }
  }
}

}  // namespace
}  // namespace morphox
