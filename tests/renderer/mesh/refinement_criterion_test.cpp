// Refinement for the scene's poses (docs/math.md §4.2): the piecewise-linear map of a mesh
// refined to map_tolerance stays within the rendered-error target everywhere inside its
// triangles, a looser tolerance visibly does not, and the mesh size follows the poses rather
// than the cage's vertex count.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "core/geometry.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/coordinates/mean_value_maps.h"
#include "renderer/mesh/refinement_criterion.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {
namespace {

using Cage = std::vector<Vec2>;

// n vertices on alternating radii r ± a around (200, 200): a zig-zag ring.
Cage zigzag(int n, double r, double a) {
  Cage cage;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    const double radius = r + (i % 2 == 0 ? a : -a);
    cage.push_back({200 + radius * std::cos(angle), 200 + radius * std::sin(angle)});
  }
  return cage;
}

// The zig-zag straightened onto the circle of radius r, then sheared: non-affine.
Cage circle_pose(const Cage& cage, double r) {
  Cage pose;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    const double angle = 2.0 * std::numbers::pi * double(i) / double(cage.size());
    const Vec2 p{r * std::cos(angle), r * std::sin(angle)};
    pose.push_back({210 + p.x + 0.2 * p.y, 190 + p.y});
  }
  return pose;
}

MeshOptions map_options(const Cage& cage, std::vector<Cage> poses, double map_tolerance) {
  MeshOptions options;
  options.coordinates = [cage](Vec2 p, std::span<double> out) {
    mean_value_coordinates(cage, p, out);
  };
  options.poses = std::move(poses);
  options.map_tolerance = map_tolerance;
  return options;
}

Vec2 exact_map(const Cage& cage, const Cage& pose, Vec2 x) {
  std::vector<double> c(cage.size());
  mean_value_coordinates(cage, x, c);
  Vec2 y{0.0, 0.0};
  for (std::size_t i = 0; i < cage.size(); ++i) y += c[i] * pose[i];
  return y;
}

// Largest |F − I_h F| over 24 random barycentric points per triangle and its edge midpoints.
double largest_map_error(const RestMesh& mesh, const Cage& cage, const Cage& pose) {
  std::vector<Vec2> mapped(mesh.vertices.size());
  for (std::size_t v = 0; v < mapped.size(); ++v)
    mapped[v] = exact_map(cage, pose, mesh.vertices[v]);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int s = 0; s < 27; ++s) {
      double l0, l1;
      if (s < 3) {  // the edge midpoints
        l0 = s == 1 ? 0.0 : 0.5;
        l1 = s == 2 ? 0.0 : 0.5;
      } else {
        l0 = unit(random);
        l1 = unit(random);
        if (l0 + l1 > 1.0) {
          l0 = 1.0 - l0;
          l1 = 1.0 - l1;
        }
      }
      const double l2 = 1.0 - l0 - l1;
      const Vec2 x = l0 * mesh.vertices[t[0]] + l1 * mesh.vertices[t[1]] + l2 * mesh.vertices[t[2]];
      const Vec2 interpolated = l0 * mapped[t[0]] + l1 * mapped[t[1]] + l2 * mapped[t[2]];
      worst = std::max(worst, length(exact_map(cage, pose, x) - interpolated));
    }
  }
  return worst;
}

// The rendered-error target `morphox verify` checks.
constexpr double kTargetPx = 0.1;

TEST(MapRefinement, MapErrorStaysWithinTheTargetAndTheUnrefinedMeshDoesNot) {
  const Cage cage = zigzag(24, 80, 24);
  const Cage pose = circle_pose(cage, 80);
  const RestMesh refined = build_rest_mesh(cage, map_options(cage, {pose}, 0.05));
  const double error = largest_map_error(refined, cage, pose);
  EXPECT_LE(error, kTargetPx);
  // Without the criterion (a 32 px spacing alone) the same check fails: it measures the refinement.
  MeshOptions plain;
  plain.spacing = 32;
  const RestMesh loose = build_rest_mesh(cage, plain);
  EXPECT_GT(largest_map_error(loose, cage, pose), kTargetPx);
}

TEST(MapRefinement, EveryPoseIsMetNotJustTheFirst) {
  const Cage cage = zigzag(16, 80, 6);
  Cage bent = cage;
  bent[5] += Vec2{15, -8};  // one vertex pulled: a second, local deformation
  const RestMesh both =
      build_rest_mesh(cage, map_options(cage, {circle_pose(cage, 80), bent}, 0.05));
  EXPECT_LE(largest_map_error(both, cage, circle_pose(cage, 80)), kTargetPx);
  EXPECT_LE(largest_map_error(both, cage, bent), kTargetPx);
}

TEST(LocalDisplacements, ZeroForAffinePosesAndTheBendWhereOneVertexMoves) {
  const Cage cage = zigzag(16, 100, 8);
  Cage affine;
  for (Vec2 v : cage) affine.push_back({0.8 * v.x - 0.4 * v.y + 30, 0.5 * v.x + 1.1 * v.y});
  for (double d : local_displacements(cage, std::vector<Cage>{affine})) EXPECT_NEAR(d, 0.0, 1e-9);
  Cage bent = cage;
  bent[3] += Vec2{0, 10};
  const std::vector<double> delta = local_displacements(cage, std::vector<Cage>{bent});
  EXPECT_GT(delta[3], 5.0);
  // Far from the bend only what the whole cage's affine fit took of it (it is fitted first).
  EXPECT_LT(delta[10], 0.05 * delta[3]);
}

TEST(LocalDisplacements, AZigZagStraightenedOntoACircleIsABend) {
  // Every neighbourhood of the pose is nearly a line, which an affine fit of five vertices
  // matches by collapsing the zig-zag; the interior next to it is still bent by the amplitude.
  const Cage cage = zigzag(256, 100, 4);
  Cage straightened;
  for (int i = 0; i < 256; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 256;
    straightened.push_back({200 + 100 * std::cos(angle), 200 + 100 * std::sin(angle)});
  }
  for (double d : local_displacements(cage, std::vector<Cage>{straightened})) EXPECT_GT(d, 4.0);
}

// The largest |F − I_h F| with the exact map at the edge midpoints, where the check holds it
// to map_tolerance.
double largest_midpoint_error(const RestMesh& mesh, const Cage& cage, const Cage& pose) {
  std::vector<Vec2> mapped(mesh.vertices.size());
  for (std::size_t v = 0; v < mapped.size(); ++v)
    mapped[v] = exact_map(cage, pose, mesh.vertices[v]);
  double worst = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const Vec2 x = 0.5 * (mesh.vertices[a] + mesh.vertices[b]);
      worst = std::max(worst, length(exact_map(cage, pose, x) - 0.5 * (mapped[a] + mapped[b])));
    }
  }
  return worst;
}

// The maps evaluated with the far-field expansion (MeanValueMaps, n ≥ 64): with the exact map,
// the mesh still meets map_tolerance where it is checked, it has about the size the exact
// criterion gives, and it is the same for one and two threads.
TEST(MapRefinement, FarFieldPoseMapsMeetTheToleranceWithTheExactMap) {
  const Cage cage = zigzag(64, 80, 16);
  const Cage pose = circle_pose(cage, 80);
  MeshOptions exact = map_options(cage, {pose}, 0.2);
  MeshOptions fast = exact;
  const Box2 box = bounding_box(cage);
  const auto maps = std::make_shared<MeanValueMaps>(cage, std::vector<Cage>{pose}, box.lo, box.hi);
  fast.pose_maps = [maps](Vec2 p, std::span<double> out) { maps->evaluate(p, out); };
  fast.pose_map_error = maps->error_bound();
  ASSERT_GT(fast.pose_map_error, 0.0);  // the far field is in use
  const RestMesh reference = build_rest_mesh(cage, exact);
  RestMesh mesh, serial;
  {
    const ThreadLimit two(2);
    mesh = build_rest_mesh(cage, fast);
  }
  {
    const ThreadLimit one(1);
    serial = build_rest_mesh(cage, fast);
  }
  // Deterministic: the far values a cell gets do not depend on which thread built it.
  EXPECT_EQ(serial.vertices, mesh.vertices);
  EXPECT_EQ(serial.triangles, mesh.triangles);
  EXPECT_LE(largest_midpoint_error(mesh, cage, pose), fast.map_tolerance);
  const double ratio = double(mesh.vertices.size()) / double(reference.vertices.size());
  EXPECT_NEAR(ratio, 1.0, 0.01);
}

TEST(MapRefinement, PoseMapErrorMustLeaveRoomInTheTolerance) {
  const Cage cage = zigzag(8, 100, 8);
  MeshOptions options = map_options(cage, {circle_pose(cage, 100)}, 0.05);
  options.pose_maps = [](Vec2 p, std::span<double> out) { out[0] = p.x, out[1] = p.y; };
  options.pose_map_error = 0.025;
  EXPECT_THROW(build_rest_mesh(cage, options), std::invalid_argument);
  options.pose_map_error = -1.0;
  EXPECT_THROW(build_rest_mesh(cage, options), std::invalid_argument);
}

TEST(MapRefinement, BadPosesAreRefused) {
  const Cage cage = zigzag(8, 100, 8);
  MeshOptions options = map_options(cage, {Cage(3, Vec2{0, 0})}, 0.05);
  EXPECT_THROW(build_rest_mesh(cage, options), std::invalid_argument);
  options = map_options(cage, {cage}, 0.0);
  EXPECT_THROW(build_rest_mesh(cage, options), std::invalid_argument);
}

TEST(MapRefinement, StopsAtTheVertexBudget) {
  const Cage cage = zigzag(48, 150, 12);
  MeshOptions options = map_options(cage, {circle_pose(cage, 150)}, 0.05);
  options.max_vertices = 500;
  EXPECT_THROW(build_rest_mesh(cage, options), MeshTooLarge);
  // build_rest_mesh_within says so as a result, with what the mesh had when it stopped.
  const RestMeshBuild stopped = build_rest_mesh_within(cage, options);
  EXPECT_FALSE(stopped.mesh);
  EXPECT_GT(stopped.vertices_needed, 500u);
  options.max_vertices = 0;
  const RestMeshBuild whole = build_rest_mesh_within(cage, options);
  ASSERT_TRUE(whole.mesh);
  EXPECT_GT(whole.mesh->vertices.size(), 500u);
  EXPECT_EQ(whole.vertices_needed, 0u);
  EXPECT_EQ(whole.mesh->triangles, build_rest_mesh(cage, options).triangles);
}

}  // namespace
}  // namespace morphox
