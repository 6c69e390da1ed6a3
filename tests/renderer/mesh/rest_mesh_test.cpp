#include "renderer/mesh/rest_mesh.h"

#include "core/cancel.h"
#include "core/geometry.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "renderer/coordinates/mean_value.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace morphox {
namespace {

using Cage = std::vector<Vec2>;

// ---- Cages ----------------------------------------------------------------------------

Cage square_cage() {
  return {{100, 100}, {300, 100}, {300, 300}, {100, 300}};
}

Cage l_cage() {
  return {{50, 50}, {250, 50}, {250, 130}, {130, 130}, {130, 300}, {50, 300}};
}

Cage u_cage() {
  return {{40, 40}, {100, 40}, {100, 220}, {180, 220}, {180, 40}, {240, 40}, {240, 300}, {40, 300}};
}

Cage star_cage(int points, Vec2 centre, double outer, double inner) {
  Cage cage;
  for (int k = 0; k < 2 * points; ++k) {
    const double angle = std::numbers::pi * k / points;
    const double r = k % 2 == 0 ? outer : inner;
    cage.push_back({centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)});
  }
  return cage;
}

Cage reversed(Cage cage) {
  std::reverse(cage.begin(), cage.end());
  return cage;
}

double polygon_area(const Cage& cage) {
  return std::abs(signed_area(cage));
}

double triangle_area(const RestMesh& mesh, const std::array<int, 3>& t) {
  const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
  return 0.5 * cross(b - a, c - a);
}

std::pair<int, int> edge_key(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

// Mesh edge → the vertices opposite it (one or two).
std::map<std::pair<int, int>, std::vector<int>> edge_opposites(const RestMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> result;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      result[edge_key(t[(k + 1) % 3], t[(k + 2) % 3])].push_back(t[k]);
    }
  }
  return result;
}

// Boundary nodes of each cage edge sorted by t, closed by the next cage vertex.
std::vector<std::vector<int>> cage_edge_chains(const RestMesh& mesh, int n) {
  std::vector<std::vector<std::pair<double, int>>> by_t(n);
  for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
    const CageLocation& location = mesh.cage_location[v];
    if (location.edge >= 0) by_t[location.edge].push_back({location.t, v});
  }
  std::vector<std::vector<int>> chains(n);
  for (int j = 0; j < n; ++j) {
    std::sort(by_t[j].begin(), by_t[j].end());
    for (const auto& [t, v] : by_t[j]) chains[j].push_back(v);
  }
  // The end of edge j is the start (t = 0) of edge j + 1.
  for (int j = 0; j < n; ++j) {
    if (!chains[(j + 1) % n].empty()) chains[j].push_back(chains[(j + 1) % n].front());
  }
  return chains;
}

// Checks every structural property of a mesh of `cage` built with `options`.
void expect_valid_mesh(const RestMesh& mesh, const Cage& cage, const MeshOptions& options) {
  const int n = static_cast<int>(cage.size());
  ASSERT_EQ(mesh.cage_location.size(), mesh.vertices.size());
  ASSERT_EQ(mesh.inside_cage.size(), mesh.triangles.size());
  ASSERT_FALSE(mesh.triangles.empty());

  // Cage vertices present at their exact input coordinates, with {j, 0}.
  for (int j = 0; j < n; ++j) {
    const auto it = std::find(mesh.vertices.begin(), mesh.vertices.end(), cage[j]);
    ASSERT_NE(it, mesh.vertices.end()) << "cage vertex " << j << " missing";
    const CageLocation& location = mesh.cage_location[it - mesh.vertices.begin()];
    EXPECT_EQ(location.edge, j);
    EXPECT_EQ(location.t, 0.0);
  }

  // Recorded locations reconstruct positions.
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const CageLocation& location = mesh.cage_location[v];
    if (location.edge < 0) continue;
    ASSERT_LT(location.edge, n);
    EXPECT_GE(location.t, 0.0);
    EXPECT_LT(location.t, 1.0);
    const Vec2 a = cage[location.edge], b = cage[(location.edge + 1) % n];
    const Vec2 p = (1.0 - location.t) * a + location.t * b;
    EXPECT_LE(length(p - mesh.vertices[v]), 1e-9 * std::max(1.0, length(b - a)))
        << "vertex " << v << " on edge " << location.edge;
  }

  // Every cage edge is the union of mesh edges: consecutive boundary nodes are joined.
  const auto opposites = edge_opposites(mesh);
  std::set<std::pair<int, int>> cage_pieces;
  const auto chains = cage_edge_chains(mesh, n);
  for (int j = 0; j < n; ++j) {
    const Vec2 a = cage[j], b = cage[(j + 1) % n];
    ASSERT_GE(chains[j].size(), 2u);
    EXPECT_EQ(mesh.vertices[chains[j].front()], a);
    EXPECT_EQ(mesh.vertices[chains[j].back()], b);
    double total = 0.0;
    for (std::size_t k = 0; k + 1 < chains[j].size(); ++k) {
      const auto key = edge_key(chains[j][k], chains[j][k + 1]);
      EXPECT_TRUE(opposites.count(key))
          << "cage edge " << j << " piece " << k << " not a mesh edge";
      cage_pieces.insert(key);
      total += length(mesh.vertices[key.second] - mesh.vertices[key.first]);
    }
    EXPECT_NEAR(total, length(b - a), 1e-9 * length(b - a));
  }

  // Orientation, areas, edge lengths.
  double area = 0.0, area_inside = 0.0, longest = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const double a = triangle_area(mesh, tri);
    EXPECT_GT(a, 1e-12) << "triangle " << t << " not positively oriented or degenerate";
    area += a;
    if (mesh.inside_cage[t]) area_inside += a;
    for (int k = 0; k < 3; ++k) {
      longest = std::max(longest, length(mesh.vertices[tri[(k + 1) % 3]] - mesh.vertices[tri[k]]));
    }
  }
  const double cage_area = polygon_area(cage);
  EXPECT_NEAR(area_inside, cage_area, 1e-9 * cage_area);
  if (options.include_exterior) {
    const std::array<Vec2, 2> corners = {options.domain_min, options.domain_max};
    const Box2 domain = bounding_box(cage, bounding_box(corners));
    const double rect_area = (domain.hi.x - domain.lo.x) * (domain.hi.y - domain.lo.y);
    EXPECT_NEAR(area, rect_area, 1e-9 * rect_area);
  } else {
    EXPECT_NEAR(area, cage_area, 1e-9 * cage_area);
    EXPECT_TRUE(
        std::all_of(mesh.inside_cage.begin(), mesh.inside_cage.end(), [](bool b) { return b; }));
  }
  EXPECT_LE(longest, options.spacing * (1.0 + 1e-9));

  // Local Delaunay: opposite angles of every interior non-cage edge sum to ≤ π.
  auto angle_at = [&](int c, int a, int b) {
    const Vec2 u = mesh.vertices[a] - mesh.vertices[c], w = mesh.vertices[b] - mesh.vertices[c];
    return std::atan2(std::abs(cross(u, w)), dot(u, w));
  };
  int interior_edges = 0;
  for (const auto& [key, opposite] : opposites) {
    ASSERT_LE(opposite.size(), 2u) << "non-manifold edge";
    if (opposite.size() < 2 || cage_pieces.count(key)) continue;
    ++interior_edges;
    const double sum =
        angle_at(opposite[0], key.first, key.second) + angle_at(opposite[1], key.first, key.second);
    EXPECT_LE(sum, std::numbers::pi + 1e-9) << "edge " << key.first << "-" << key.second;
  }
  EXPECT_GT(interior_edges, 0);
}

// ---- Shape × orientation × mode ------------------------------------------------------

struct ShapeCase {
  std::string name;
  Cage cage;
  double spacing;
};

std::vector<ShapeCase> shape_cases() {
  std::vector<ShapeCase> cases = {
      {"square", square_cage(), 16.0},
      {"l_shape", l_cage(), 12.0},
      {"u_shape", u_cage(), 12.0},
      {"star10", star_cage(10, {200, 200}, 150, 60), 10.0},
  };
  const std::size_t count = cases.size();
  for (std::size_t i = 0; i < count; ++i) {
    cases.push_back({cases[i].name + "_reversed", reversed(cases[i].cage), cases[i].spacing});
  }
  return cases;
}

class RestMeshShapes : public ::testing::TestWithParam<std::tuple<ShapeCase, bool>> {};

TEST_P(RestMeshShapes, MeshIsConformingDelaunayAndCoversDomain) {
  const auto& [shape, exterior] = GetParam();
  MeshOptions options;
  options.spacing = shape.spacing;
  options.include_exterior = exterior;
  options.domain_min = {0, 0};
  options.domain_max = {400, 360};
  const RestMesh mesh = build_rest_mesh(shape.cage, options);
  expect_valid_mesh(mesh, shape.cage, options);
  // Cage vertices come first, in user order.
  for (std::size_t j = 0; j < shape.cage.size(); ++j) EXPECT_EQ(mesh.vertices[j], shape.cage[j]);
}

INSTANTIATE_TEST_SUITE_P(RestMesh, RestMeshShapes,
                         ::testing::Combine(::testing::ValuesIn(shape_cases()), ::testing::Bool()),
                         [](const auto& info) {
                           return std::get<0>(info.param).name +
                                  (std::get<1>(info.param) ? "_exterior" : "_interior");
                         });

// ---- Grading -------------------------------------------------------------------------

// Mean edge length of triangles incident to vertex v.
double mean_incident_edge(const RestMesh& mesh, int v) {
  double total = 0.0;
  int count = 0;
  for (const auto& t : mesh.triangles) {
    if (t[0] != v && t[1] != v && t[2] != v) continue;
    for (int k = 0; k < 3; ++k) {
      total += length(mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]);
      ++count;
    }
  }
  return count ? total / count : 0.0;
}

TEST(RestMeshGrading, TrianglesAreSmallerNearCageVertices) {
  const Cage cage = square_cage();
  MeshOptions options;
  options.spacing = 10.0;
  const RestMesh mesh = build_rest_mesh(cage, options);
  // Far from every cage vertex (the square's centre) the mesh is at full spacing.
  double far_total = 0.0;
  int far_count = 0;
  for (const auto& t : mesh.triangles) {
    const Vec2 c = (1.0 / 3.0) * (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]);
    if (length(c - Vec2{200, 200}) > 40.0) continue;
    for (int k = 0; k < 3; ++k) {
      far_total += length(mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]);
    }
    far_count += 3;
  }
  ASSERT_GT(far_count, 0);
  const double far_mean = far_total / far_count;
  EXPECT_GT(far_mean, 0.5 * options.spacing);
  for (int j = 0; j < 4; ++j) {
    EXPECT_LT(mean_incident_edge(mesh, j), 0.5 * far_mean) << "cage vertex " << j;
    // Near size spacing / 4; the mean includes the edges opposite the vertex and those to
    // the interior points kept 0.6 × the size away from the cage edges.
    EXPECT_LE(mean_incident_edge(mesh, j), 1.25 * options.spacing / 4.0);
  }
}

// Meshes of `cage` at spacing 12 with and without the singular-vertex grading (the graded
// one checked for validity).
struct GradedPair {
  RestMesh with, without;
};
GradedPair graded_and_plain(const Cage& cage) {
  MeshOptions graded;
  graded.spacing = 12.0;
  MeshOptions plain = graded;
  plain.grade_singular_vertices = false;
  GradedPair out{build_rest_mesh(cage, graded), build_rest_mesh(cage, plain)};
  expect_valid_mesh(out.with, cage, graded);
  return out;
}

TEST(RestMeshGrading, ReflexVerticesAreRefinedMost) {
  const Cage cage = l_cage();  // vertex 3 (130, 130) is reflex
  const auto [with, without] = graded_and_plain(cage);
  EXPECT_LT(mean_incident_edge(with, 3), 0.6 * mean_incident_edge(without, 3));
  EXPECT_LT(mean_incident_edge(with, 3), mean_incident_edge(with, 0));
  EXPECT_GT(with.triangles.size(), without.triangles.size());
}

// Harmonic solutions are singular (λ = π/θ < 2) at obtuse and straight vertices too: they
// are graded like reflex ones, while sharper vertices (smooth there) keep the plain grading.
TEST(RestMeshGrading, ObtuseAndStraightVerticesAreGraded) {
  // Vertex 1 is straight (180°), 3 sharp (71°), 4 reflex (250°), 7 obtuse (146°).
  const Cage cage = {{0, 0},   {60, 0},   {120, 0},  {130, 70},
                     {80, 60}, {50, 110}, {15, 100}, {-8, 50}};
  const auto [with, without] = graded_and_plain(cage);
  for (int v : {1, 4, 7}) {
    EXPECT_LT(mean_incident_edge(with, v), 0.6 * mean_incident_edge(without, v)) << v;
  }
  EXPECT_NEAR(mean_incident_edge(with, 3), mean_incident_edge(without, 3),
              0.25 * mean_incident_edge(without, 3));
}

// The harmonic grading at reflex vertices follows the tolerance (h ∝ sqrt(tolerance)), below
// the spacing / 16 floor of the near-vertex grading, and leaves right angles alone.
TEST(RestMeshGrading, ReflexGradingFollowsTheTolerance) {
  const Cage cage = l_cage();  // vertex 3 (130, 130) is reflex
  MeshOptions coarse;
  coarse.spacing = 12.0;
  MeshOptions fine = coarse;
  fine.tolerance = coarse.tolerance / 16.0;
  const RestMesh a = build_rest_mesh(cage, coarse);
  const RestMesh b = build_rest_mesh(cage, fine);
  expect_valid_mesh(b, cage, fine);
  EXPECT_LT(mean_incident_edge(a, 3), coarse.spacing / 16.0);
  // 4× finer sizes around the vertex (next to it both stop at min_spacing): ≈ 16× the nodes
  // within 20 px; 6× allows for the floor and the lattice's power-of-two levels.
  auto nodes_near = [&](const RestMesh& mesh) {
    return std::count_if(mesh.vertices.begin(), mesh.vertices.end(),
                         [&](Vec2 v) { return length(v - cage[3]) < 20.0; });
  };
  EXPECT_GT(nodes_near(b), 6 * nodes_near(a));
  // Vertex 1 lies beyond ℓ = 120 px (the reflex vertex's shorter edge), where the grading
  // only grows (vertex 0, 113 px away, is within it).
  EXPECT_NEAR(mean_incident_edge(b, 1), mean_incident_edge(a, 1), 0.25 * mean_incident_edge(a, 1));
}

// ---- Coordinate-error refinement -----------------------------------------------------

// Smooth, nonlinear stand-in for cage coordinates: normalised Gaussian weights (a partition
// of unity; not linearly precise, which does not matter for interpolation error).
CoordinateFunction gaussian_coordinates(const Cage& cage, double sigma) {
  return [cage, sigma](Vec2 x, std::span<double> out) {
    double total = 0.0;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      const Vec2 d = x - cage[i];
      out[i] = std::exp(-dot(d, d) / (sigma * sigma)) + 1e-3;
      total += out[i];
    }
    for (double& c : out) c /= total;
  };
}

// Largest Σ_i |c_i(p) − I_h c_i(p)| over every triangle's edge midpoints and centroid.
double max_interpolation_error(const RestMesh& mesh, const CoordinateFunction& f, int n) {
  std::vector<double> ca(n), cb(n), cc(n), cp(n);
  double worst = 0.0;
  const double third = 1.0 / 3.0;
  const double lambdas[4][3] = {{third, third, third}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}};
  for (const auto& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    f(a, ca);
    f(b, cb);
    f(c, cc);
    for (const auto& l : lambdas) {
      f(l[0] * a + l[1] * b + l[2] * c, cp);
      double error = 0.0;
      for (int i = 0; i < n; ++i)
        error += std::abs(cp[i] - (l[0] * ca[i] + l[1] * cb[i] + l[2] * cc[i]));
      worst = std::max(worst, error);
    }
  }
  return worst;
}

class RestMeshCoordinateModes : public ::testing::TestWithParam<bool> {};

TEST_P(RestMeshCoordinateModes, InterpolationErrorMeetsTolerance) {
  const bool exterior = GetParam();
  const Cage cage = star_cage(5, {200, 180}, 150, 70);
  MeshOptions options;
  options.spacing = 16.0;
  options.tolerance = 2e-3;
  options.include_exterior = exterior;
  options.domain_min = {0, 0};
  options.domain_max = {400, 360};
  const CoordinateFunction f = gaussian_coordinates(cage, 40.0);
  const int n = static_cast<int>(cage.size());

  const RestMesh coarse = build_rest_mesh(cage, options);
  options.coordinates = f;
  const RestMesh fine = build_rest_mesh(cage, options);
  expect_valid_mesh(fine, cage, options);

  EXPECT_GT(max_interpolation_error(coarse, f, n), options.tolerance);  // the test bites
  EXPECT_LE(max_interpolation_error(fine, f, n), options.tolerance);
  EXPECT_GT(fine.triangles.size(), coarse.triangles.size());
}

INSTANTIATE_TEST_SUITE_P(RestMesh, RestMeshCoordinateModes, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "exterior" : "interior"; });

// The L cage's mean value coordinates refined to 2e-3 on a domain around it.
MeshOptions l_cage_mean_value_options(const Cage& cage) {
  MeshOptions options;
  options.spacing = 16.0;
  options.tolerance = 2e-3;
  options.min_spacing = 0.25;
  options.include_exterior = true;
  options.domain_min = {0, 0};
  options.domain_max = {300, 350};
  options.coordinates = [cage](Vec2 x, std::span<double> out) {
    mean_value_coordinates(cage, x, out);
  };
  return options;
}

TEST(RestMeshCoordinates, MeanValueCoordinatesMeetTolerance) {
  // The real consumer: MVC are C⁰ only at cage vertices, where min_spacing stops refinement.
  const Cage cage = l_cage();
  const MeshOptions options = l_cage_mean_value_options(cage);
  const RestMesh mesh = build_rest_mesh(cage, options);
  expect_valid_mesh(mesh, cage, options);
  const int n = static_cast<int>(cage.size());
  // Triangles at the min_spacing floor may keep a larger error; all others meet the tolerance.
  RestMesh coarse_free = mesh;
  coarse_free.triangles.clear();
  for (const auto& t : mesh.triangles) {
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
      longest = std::max(longest, length(mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]));
    }
    if (longest > 2.0 * options.min_spacing) coarse_free.triangles.push_back(t);
  }
  EXPECT_GT(coarse_free.triangles.size(), 0.95 * mesh.triangles.size());
  EXPECT_LE(max_interpolation_error(coarse_free, options.coordinates, n), options.tolerance);
}

// The build polls MeshOptions::cancel inside its steps, not only between them: set as a step
// starts, the build throws Cancelled before that step's coordinate evaluations (the size
// field's grid, the seeds' values, a round's checks) have run, where an uncancelled build
// makes tens of thousands. The steps are announced in order.
TEST(RestMeshCancel, ASetFlagStopsTheStepInProgress) {
  const Cage cage = l_cage();
  MeshOptions options = l_cage_mean_value_options(cage);
  std::atomic<long> evaluations{0};
  options.coordinates = [&](Vec2 x, std::span<double> out) {
    ++evaluations;
    mean_value_coordinates(cage, x, out);
  };
  std::vector<std::string> steps;
  options.on_step = [&](std::string_view step) { steps.emplace_back(step); };
  build_rest_mesh(cage, options);
  const long uncancelled = evaluations.load();
  EXPECT_GT(uncancelled, 20000);
  ASSERT_GE(steps.size(), 5u);
  EXPECT_EQ(
      std::vector<std::string>(steps.begin(), steps.begin() + 4),
      (std::vector<std::string>{"size field", "seeds", "triangulation", "refinement round 1"}));
  EXPECT_EQ(steps.back(), "numbering");
  for (const char* stop_at : {"size field", "triangulation", "refinement round 1"}) {
    std::atomic<bool> cancel{false};
    long at_flag = -1;
    options.cancel = &cancel;
    options.on_step = [&](std::string_view step) {
      if (step != stop_at) return;
      at_flag = evaluations.load();
      cancel = true;
    };
    evaluations = 0;
    EXPECT_THROW(build_rest_mesh(cage, options), Cancelled) << stop_at;
    ASSERT_GE(at_flag, 0) << stop_at;
    EXPECT_LT(evaluations.load() - at_flag, 1000) << stop_at;
  }
}

// Harmonic scenes (coordinates + grade_singular_vertices) skip the mean value check within the
// shorter edge's length of convex vertices of at most 60° (SizeField::kSmoothReach), where
// harmonic coordinates are smooth: the mesh stays valid, the check still holds everywhere
// else, and the spikes get fewer nodes than with the check.
TEST(RestMeshCoordinates, HarmonicMeshSkipsTheCheckOnlyAtSharpConvexVertices) {
  const Cage cage = star_cage(8, {300, 300}, 260, 150);  // 8 spikes of 51°
  MeshOptions options;
  options.spacing = 16.0;
  options.tolerance = 2e-3;
  options.min_spacing = 0.25;
  options.coordinates = [cage](Vec2 x, std::span<double> out) {
    mean_value_coordinates(cage, x, out);
  };
  options.check_sharp_vertices = false;  // as mesh_options_for sets for harmonic scenes
  MeshOptions mean_value = options;
  mean_value.grade_singular_vertices = false;
  const RestMesh mesh = build_rest_mesh(cage, options);
  const RestMesh checked = build_rest_mesh(cage, mean_value);
  expect_valid_mesh(mesh, cage, options);
  const int n = static_cast<int>(cage.size());
  auto unchecked = [&](Vec2 p) {
    for (int i = 0; i < n; i += 2) {  // even vertices are the spike tips
      const double shorter =
          std::min(length(cage[i] - cage[(i + n - 1) % n]), length(cage[(i + 1) % n] - cage[i]));
      if (length(p - cage[i]) < shorter) return true;
    }
    return false;
  };
  RestMesh away = mesh;
  away.triangles.clear();
  for (const auto& t : mesh.triangles) {
    double longest = 0.0;
    Vec2 centre{0, 0};
    for (int k = 0; k < 3; ++k) {
      longest = std::max(longest, length(mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]));
      centre += (1.0 / 3.0) * mesh.vertices[t[k]];
    }
    if (longest > 2.0 * options.min_spacing && !unchecked(centre)) away.triangles.push_back(t);
  }
  EXPECT_GT(away.triangles.size(), 0.3 * mesh.triangles.size());
  EXPECT_LE(max_interpolation_error(away, options.coordinates, n), options.tolerance);
  auto count_at_tips = [&](const RestMesh& m) {
    return std::count_if(m.vertices.begin(), m.vertices.end(), [&](Vec2 v) {
      return unchecked(v) && length(v - Vec2{300, 300}) > 200.0;
    });
  };
  EXPECT_LT(count_at_tips(mesh), count_at_tips(checked));
}

// Without the a-posteriori pass (harmonic scenes) the coordinates are evaluated for the
// a-priori sizes only — not at the mesh vertices, edge midpoints and centroids — and the mesh
// is valid. (Its size is not comparable: the checked mesh starts from coarser seeds, within √2
// of the size field, and refines them.)
TEST(RestMeshCoordinates, APrioriOnlyMeshSkipsTheCheck) {
  const Cage cage = l_cage();
  std::atomic<long> evaluations = 0;
  MeshOptions checked;
  checked.spacing = 12.0;
  checked.coordinates = [&cage, &evaluations](Vec2 x, std::span<double> out) {
    ++evaluations;
    mean_value_coordinates(cage, x, out);
  };
  MeshOptions a_priori = checked;
  a_priori.refine_a_posteriori = false;
  const RestMesh full = build_rest_mesh(cage, checked);
  const long full_evaluations = evaluations.exchange(0);
  const RestMesh mesh = build_rest_mesh(cage, a_priori);
  expect_valid_mesh(mesh, cage, a_priori);
  EXPECT_LE(evaluations + long(full.vertices.size() + full.triangles.size()), full_evaluations);
}

TEST(RestMeshCoordinates, StopsAtMinSpacing) {
  // Coordinates with a kink at every cage vertex never meet a tiny tolerance there; the
  // refinement must stop near min_spacing instead of running forever.
  const Cage cage = square_cage();
  MeshOptions options;
  options.spacing = 16.0;
  options.tolerance = 1e-9;
  options.min_spacing = 1.0;
  options.coordinates = [cage](Vec2 x, std::span<double> out) {
    double total = 0.0;
    for (std::size_t i = 0; i < cage.size(); ++i) {
      out[i] = 1.0 / (length(x - cage[i]) + 1.0);
      total += out[i];
    }
    for (double& c : out) c /= total;
  };
  const RestMesh mesh = build_rest_mesh(cage, options);
  expect_valid_mesh(mesh, cage, options);
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      shortest = std::min(shortest, length(mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]]));
    }
  }
  EXPECT_GT(shortest, 0.5 * options.min_spacing);
}

// ---- Determinism and validation -------------------------------------------------------

TEST(RestMeshDeterminism, IdenticalForAnyThreadCount) {
  // The error checks run in parallel; the mesh must not depend on how.
  const Cage cage = star_cage(10, {200, 200}, 150, 60);
  MeshOptions options;
  options.spacing = 10.0;
  options.include_exterior = true;
  options.domain_min = {0, 0};
  options.domain_max = {400, 400};
  options.tolerance = 2e-3;
  options.coordinates = gaussian_coordinates(cage, 40.0);
  RestMesh a, b;
  {
    const ThreadLimit serial(1);
    a = build_rest_mesh(cage, options);
  }
  {
    const ThreadLimit all(2);
    b = build_rest_mesh(cage, options);
  }
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.inside_cage, b.inside_cage);
  for (std::size_t v = 0; v < a.vertices.size(); ++v) {
    EXPECT_EQ(a.vertices[v], b.vertices[v]);
    EXPECT_EQ(a.cage_location[v].edge, b.cage_location[v].edge);
    EXPECT_EQ(a.cage_location[v].t, b.cage_location[v].t);
  }
}

TEST(RestMeshDeterminism, InteriorGradedMeshIdenticalForAnyThreadCount) {
  // Seeding refines its lattice cells and filters its corners in parallel; a harmonic-style
  // interior mesh (graded at reflex vertices, mean value check) must not depend on how.
  const Cage cage = star_cage(12, {300, 250}, 220, 90);
  MeshOptions options;
  options.spacing = 8.0;
  options.grade_singular_vertices = true;
  options.check_sharp_vertices = false;
  options.coordinates = [cage](Vec2 x, std::span<double> out) {
    mean_value_coordinates(cage, x, out);
  };
  RestMesh a, b;
  {
    const ThreadLimit serial(1);
    a = build_rest_mesh(cage, options);
  }
  {
    const ThreadLimit all(3);
    b = build_rest_mesh(cage, options);
  }
  expect_valid_mesh(b, cage, options);
  ASSERT_EQ(a.vertices, b.vertices);
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.inside_cage, b.inside_cage);
  for (std::size_t v = 0; v < a.vertices.size(); ++v) {
    EXPECT_EQ(a.cage_location[v].edge, b.cage_location[v].edge);
    EXPECT_EQ(a.cage_location[v].t, b.cage_location[v].t);
  }
}

TEST(RestMeshBoundary, PointsOnPixelGridEdgesStayOnTheRasterGrid) {
  // Cage vertices on whole pixels: every boundary node lies on the 1/256 px grid of the
  // rasterizer, exactly on its cage edge, so snapping keeps the cage edges straight.
  const Cage cage = {{6, 8}, {30, 4}, {58, 10}, {50, 24}, {59, 42}, {32, 36}, {20, 44}, {10, 30}};
  MeshOptions options;
  options.coordinates = [cage](Vec2 x, std::span<double> out) {
    mean_value_coordinates(cage, x, out);
  };
  const RestMesh mesh = build_rest_mesh(cage, options);
  expect_valid_mesh(mesh, cage, options);
  int checked = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const CageLocation& location = mesh.cage_location[v];
    if (location.edge < 0 || location.t == 0.0) continue;
    const Vec2 a = cage[location.edge], b = cage[(location.edge + 1) % cage.size()];
    // Edge 5, (32, 36) → (20, 44), has grid points every 0.014 px; edge 1 only every 0.11 px.
    if (location.edge != 5) continue;
    const Vec2 p = mesh.vertices[v] * 256.0;
    EXPECT_EQ(p.x, std::round(p.x));
    EXPECT_EQ(p.y, std::round(p.y));
    EXPECT_EQ(cross(b - a, mesh.vertices[v] - a), 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(RestMeshValidation, RejectsBadInput) {
  const Cage cage = square_cage();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double spacing : {0.0, -1.0, nan, inf}) {
    MeshOptions options;
    options.spacing = spacing;
    EXPECT_THROW(build_rest_mesh(cage, options), std::invalid_argument) << spacing;
  }
  MeshOptions options;
  const Cage two = {{0, 0}, {10, 0}};
  EXPECT_THROW(build_rest_mesh(two, options), std::invalid_argument);
  const Cage with_nan = {{0, 0}, {10, 0}, {nan, 10}};
  EXPECT_THROW(build_rest_mesh(with_nan, options), std::invalid_argument);
  const Cage bow_tie = {{0, 0}, {100, 100}, {100, 0}, {0, 100}};
  EXPECT_THROW(build_rest_mesh(bow_tie, options), std::invalid_argument);
  const Cage repeated = {{0, 0}, {100, 0}, {100, 0}, {0, 100}};
  EXPECT_THROW(build_rest_mesh(repeated, options), std::invalid_argument);
  MeshOptions bad_min;
  bad_min.min_spacing = 0.0;
  EXPECT_THROW(build_rest_mesh(cage, bad_min), std::invalid_argument);
  MeshOptions bad_domain;
  bad_domain.include_exterior = true;
  bad_domain.domain_max = {inf, 10};
  EXPECT_THROW(build_rest_mesh(cage, bad_domain), std::invalid_argument);
}

TEST(RestMeshExterior, DomainGrowsToContainTheCage) {
  // The rectangle is smaller than the cage; the cage bounding box touches the domain edges.
  const Cage cage = l_cage();
  MeshOptions options;
  options.spacing = 12.0;
  options.include_exterior = true;
  options.domain_min = {60, 60};
  options.domain_max = {200, 200};
  const RestMesh mesh = build_rest_mesh(cage, options);
  expect_valid_mesh(mesh, cage, options);
}

}  // namespace
}  // namespace morphox
