// Green coordinates in the renderer: similarity poses, the exact map and Jacobian, partial
// cages (open edges) and their continuity.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/polygon.h"
#include "renderer/coordinates/green.h"
#include "renderer/deform/deform_mesh.h"
#include "renderer/deform/green_map.h"
#include "renderer/raster/sampling.h"
#include "renderer/render/frame_renderer.h"
#include "scene/scene_io.h"
#include "tests/renderer/render/green_scenes.h"
#include "tests/test_support.h"

namespace morphox {
namespace {

using testing::green_arrow_cage;
using testing::green_scene;
using testing::pattern_image;
using testing::wavy_pose;

// A rotation by 0.3 rad, scale 1.1 and shift: the Green map reproduces it exactly.
Vec2 similarity(Vec2 p) {
  const double c = 1.1 * std::cos(0.3), s = 1.1 * std::sin(0.3);
  return {c * p.x - s * p.y + 7.0, s * p.x + c * p.y - 5.0};
}
Vec2 similarity_inverse(Vec2 q) {
  const double c = std::cos(0.3) / 1.1, s = std::sin(0.3) / 1.1;
  const Vec2 d{q.x - 7.0, q.y + 5.0};
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}

double distance_to_polygon(const std::vector<Vec2>& polygon, Vec2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const double t = std::clamp(dot(p - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
    best = std::min(best, length(p - (a + t * (b - a))));
  }
  return best;
}

TEST(GreenRender, SimilarityPoseEqualsASimilarityWarpOfTheSource) {
  // With and without an open edge: beyond it the continued map is the same similarity.
  for (const std::vector<int>& open_edges : {std::vector<int>{}, std::vector<int>{1, 3}}) {
    const Scene scene = green_scene(open_edges);
    const PreparedScene prepared = prepare_scene(scene, pattern_image(96, 72));
    Pose pose;
    for (Vec2 v : scene.cage) pose.push_back(similarity(v));
    const Image out = render_pose(prepared, pose);
    int compared = 0, beyond = 0;
    for (int y = 0; y < 72; ++y) {
      for (int x = 0; x < 96; ++x) {
        const Vec2 src = similarity_inverse({x + 0.5, y + 0.5});
        const int branch = green_branch(scene.cage, open_edges, src);
        // A pixel away from where drawing starts or stops (cage, region sides, image border).
        if (branch == kGreenNotDrawn || distance_to_polygon(scene.cage, src) < 1.5) continue;
        if (src.x < 1.5 || src.y < 1.5 || src.x > 94.5 || src.y > 70.5) continue;
        if (branch >= 0 && green_branch(scene.cage, open_edges, src + Vec2{2, 0}) != branch)
          continue;
        if (branch >= 0 && green_branch(scene.cage, open_edges, src - Vec2{2, 0}) != branch)
          continue;
        if (branch >= 0 && green_branch(scene.cage, open_edges, src + Vec2{0, 2}) != branch)
          continue;
        if (branch >= 0 && green_branch(scene.cage, open_edges, src - Vec2{0, 2}) != branch)
          continue;
        float expected[4];
        sample_bilinear(prepared.source, src, expected);
        // The mesh reproduces the similarity to rounding (1e-12 px), so only float rounding
        // of the sample remains.
        for (int c = 0; c < 4; ++c) {
          ASSERT_NEAR(out.at(x, y)[c], expected[c], 1e-5) << x << "," << y << " branch " << branch;
        }
        ++compared;
        beyond += branch >= 0;
      }
    }
    EXPECT_GT(compared, 1500);
    if (!open_edges.empty()) {
      EXPECT_GT(beyond, 100);
    }
  }
}

TEST(GreenRender, OutsideTheCageAndBeyondNoOpenEdgeIsTransparent) {
  // A larger image, so that most of it is outside the cage and beyond no open edge.
  const Scene scene = green_scene({1});
  const PreparedScene prepared = prepare_scene(scene, pattern_image(192, 144));
  const Image out = render_pose(prepared, scene.cage);
  int checked = 0;
  for (int y = 0; y < 144; ++y) {
    for (int x = 0; x < 192; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      if (green_branch(scene.cage, scene.coordinates.green.open_edges, p) != kGreenNotDrawn) {
        continue;
      }
      // Region sides follow mesh triangles: stay a mesh spacing away from them.
      bool near_drawn = false;
      for (double dx = -16; dx <= 16 && !near_drawn; dx += 2) {
        for (double dy = -16; dy <= 16 && !near_drawn; dy += 2) {
          near_drawn = green_branch(scene.cage, scene.coordinates.green.open_edges,
                                    p + Vec2{dx, dy}) != kGreenNotDrawn;
        }
      }
      if (near_drawn) continue;
      EXPECT_EQ(out.at(x, y)[3], 0.0f) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(GreenRender, NoSeamAcrossAnOpenEdge) {
  // Every canvas pixel around the deformed open edge, on both sides, is drawn exactly once:
  // the interior and the continuation share the edge's vertices, so no gap and no overlap.
  const Scene scene = green_scene({1});
  const PreparedScene prepared = prepare_scene(scene, pattern_image(96, 72));
  const Pose pose = wavy_pose();
  const std::vector<std::int32_t> counts = coverage_counts(prepared, pose);
  const Vec2 a = scene.cage[1], b = scene.cage[2];
  std::vector<Vec2> normal(scene.cage.size());
  green_edge_normals(scene.cage, normal);
  int checked = 0;
  for (double t = 0.1; t <= 0.9; t += 0.02) {
    for (double beta : {-2.0, -1.0, -0.5, 0.5, 1.0, 2.0}) {
      const Vec2 rest = a + t * (b - a) + beta * normal[1];
      const Vec2 q = green_map(scene.cage, pose, beta < 0 ? kGreenInterior : 1, rest);
      const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
      ASSERT_EQ(counts[std::size_t(y) * 96 + x], 1) << "t " << t << " beta " << beta;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  // And the exact map is continuous there (docs/math.md §3.5): both sides meet on the edge.
  for (double t = 0.1; t <= 0.9; t += 0.1) {
    const Vec2 on = a + t * (b - a);
    const Vec2 inside = green_map(scene.cage, pose, kGreenInterior, on - 1e-6 * normal[1]);
    const Vec2 outside = green_map(scene.cage, pose, 1, on + 1e-6 * normal[1]);
    EXPECT_LT(length(inside - outside), 1e-4) << t;
  }
}

TEST(GreenRender, VerticesOnTheCageGetTheInteriorLimitAndOpenEdgesStayShared) {
  const Scene scene = green_scene({1, 3});
  const PreparedScene prepared = prepare_scene(scene, Image(96, 72));
  const RestMesh& mesh = prepared.mesh;
  const std::size_t n = scene.cage.size();
  const CoordinateTable table = coordinate_form(prepared.table, mesh, scene.cage);
  std::size_t on_open_edge = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (mesh.cage_location[v].edge < 0) continue;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += table.phi[v * n + i];
    // 1 for the interior branch and on the open edges; the exterior limit (0) plus a
    // partition-of-unity similarity (1) on closed edges seen from an open edge's region.
    EXPECT_NEAR(sum, 1.0, 1e-6) << v;  // float table: n roundings of 2⁻²⁴
    const int e = mesh.cage_location[v].edge;
    if ((e == 1 || e == 3) && mesh.cage_location[v].t > 0) ++on_open_edge;
  }
  EXPECT_GT(on_open_edge, 2u);
  // No vertex strictly inside an open edge was duplicated.
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    for (std::size_t w = v + 1; w < mesh.vertices.size(); ++w) {
      if (mesh.vertices[v] != mesh.vertices[w]) continue;
      const int e = mesh.cage_location[v].edge;
      EXPECT_FALSE((e == 1 || e == 3) && mesh.cage_location[v].t > 0) << v << " " << w;
    }
  }
}

TEST(GreenRender, DeformPointsMatchesGreenDeform) {
  const std::vector<Vec2> cage = green_arrow_cage();
  const std::vector<Vec2> points = {{30, 30}, {60, 30}, {20, 50}, {50, 45}};
  const CoordinateTable table = build_point_coordinates(CoordinateMethod::green, cage, points);
  const Pose pose = wavy_pose();
  std::vector<Vec2> out(points.size());
  deform_points(table, cage, pose, out);
  const std::size_t n = cage.size();
  std::vector<double> phi(n), psi(n);
  for (std::size_t p = 0; p < points.size(); ++p) {
    green_coordinates(cage, points[p], phi, psi);
    const Vec2 expected = green_deform(cage, pose, phi, psi);
    // The table is float (coordinate_table.h): within its rounding budget, 2⁻²⁴·Σ|c|·motion.
    EXPECT_LT(length(out[p] - expected), 1e-4);
  }
}

TEST(GreenJacobian, MatchesFiniteDifferencesOfTheExactMapInsideAndBeyondAnOpenEdge) {
  const std::vector<Vec2> cage = green_arrow_cage();
  const Pose pose = wavy_pose();
  const double h = 1e-4;
  const std::vector<std::pair<Vec2, int>> points = {
      {{30, 30}, kGreenInterior}, {{60, 30}, kGreenInterior}, {{70, 6}, 1}, {{84, 40}, 3}};
  for (const auto& [p, branch] : points) {
    ASSERT_EQ(green_branch(cage, std::vector<int>{1, 3}, p), branch);
    const Jacobian2 j = green_jacobian(cage, pose, branch, p);
    const Vec2 dx = (green_map(cage, pose, branch, p + Vec2{h, 0}) -
                     green_map(cage, pose, branch, p - Vec2{h, 0})) *
                    (0.5 / h);
    const Vec2 dy = (green_map(cage, pose, branch, p + Vec2{0, h}) -
                     green_map(cage, pose, branch, p - Vec2{0, h})) *
                    (0.5 / h);
    EXPECT_NEAR(j[0], dx.x, 1e-6);
    EXPECT_NEAR(j[1], dy.x, 1e-6);
    EXPECT_NEAR(j[2], dx.y, 1e-6);
    EXPECT_NEAR(j[3], dy.y, 1e-6);
  }
}

TEST(GreenJacobian, MatchesTheRenderedMapPerTriangle) {
  // The rendered map is linear per triangle; its Jacobian there is a finite difference of the
  // exact map over the triangle, within O(h·|f''|) of the exact Jacobian at the centroid.
  const Scene scene = green_scene({1, 3});
  const PreparedScene prepared = prepare_scene(scene, Image(96, 72));
  const Pose pose = wavy_pose();
  std::vector<Vec2> deformed(prepared.mesh.vertices.size());
  deform_mesh_vertices(prepared.table, prepared.mesh, scene.cage, pose, deformed);
  const std::vector<int> branches =
      green_triangle_branches(prepared.mesh, scene.cage, scene.coordinates.green.open_edges);
  double worst = 0.0;
  int compared = 0;
  for (std::size_t t = 0; t < prepared.mesh.triangles.size(); ++t) {
    if (branches[t] == kGreenNotDrawn) continue;
    const auto& tri = prepared.mesh.triangles[t];
    // f' has a log singularity at the cage vertices (the first n mesh vertices): skip them.
    if (std::size_t(std::min({tri[0], tri[1], tri[2]})) < scene.cage.size()) continue;
    const Vec2 x0 = prepared.mesh.vertices[tri[0]], x1 = prepared.mesh.vertices[tri[1]],
               x2 = prepared.mesh.vertices[tri[2]];
    const Vec2 d1 = x1 - x0, d2 = x2 - x0, y1 = deformed[tri[1]] - deformed[tri[0]],
               y2 = deformed[tri[2]] - deformed[tri[0]];
    const double det = cross(d1, d2);
    // Y · D⁻¹ with D = [d1 d2].
    const Jacobian2 linear = {(y1.x * d2.y - y2.x * d1.y) / det, (y2.x * d1.x - y1.x * d2.x) / det,
                              (y1.y * d2.y - y2.y * d1.y) / det, (y2.y * d1.x - y1.y * d2.x) / det};
    const Jacobian2 exact =
        green_jacobian(scene.cage, pose, branches[t], (1.0 / 3.0) * (x0 + x1 + x2));
    const double scale = std::hypot(exact[0], exact[2]);
    double diff = 0.0;
    for (int k = 0; k < 4; ++k) diff = std::max(diff, std::abs(linear[k] - exact[k]));
    worst = std::max(worst, diff / scale);
    ++compared;
  }
  EXPECT_GT(compared, 300);
  // Measured 3.9e-2 (relative, worst triangle off the cage vertices).
  EXPECT_LT(worst, 0.1);
}

}  // namespace
}  // namespace morphox
