#include "renderer/mesh/rest_mesh.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "renderer/mesh/mesh_criteria.h"

namespace morphox {
namespace {

using mesh_detail::ConstraintId;
using mesh_detail::FaceHandle;
using mesh_detail::GradedVertex;
using mesh_detail::Kernel;
using mesh_detail::Mesher;
using mesh_detail::Point;
using mesh_detail::RefinementState;
using mesh_detail::RestMeshCriteria;
using mesh_detail::to_vec2;
using mesh_detail::Triangulation;
using mesh_detail::VertexHandle;
using mesh_detail::VertexInfo;

// ---- Validation and setup ----------------------------------------------------------------

bool finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Signed area with the cross(b − a, c − a) convention: > 0 for positively oriented cages.
double signed_area(std::span<const Vec2> cage) {
  double twice = 0.0;
  for (std::size_t i = 0; i < cage.size(); ++i) {
    twice += cross(cage[i], cage[(i + 1) % cage.size()]);
  }
  return 0.5 * twice;
}

void validate(std::span<const Vec2> cage, const MeshOptions& options) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("build_rest_mesh: " + what);
  };
  if (!(std::isfinite(options.spacing) && options.spacing > 0.0)) {
    fail("spacing must be finite and > 0");
  }
  if (!(std::isfinite(options.min_spacing) && options.min_spacing > 0.0)) {
    fail("min_spacing must be finite and > 0");
  }
  if (options.coordinates && !(std::isfinite(options.tolerance) && options.tolerance > 0.0)) {
    fail("tolerance must be finite and > 0");
  }
  if (cage.size() < 3) fail("the cage needs at least 3 vertices");
  for (Vec2 v : cage) {
    if (!finite(v)) fail("cage vertices must be finite");
  }
  if (options.include_exterior && !(finite(options.domain_min) && finite(options.domain_max))) {
    fail("domain_min and domain_max must be finite");
  }
  std::vector<Point> points;
  points.reserve(cage.size());
  for (Vec2 v : cage) points.emplace_back(v.x, v.y);
  // Exact predicates: repeated vertices, touching or crossing edges all count as non-simple.
  const Kernel kernel{};
  if (!CGAL::is_simple_2(points.begin(), points.end(), kernel)) {
    fail("the cage must be a simple polygon");
  }
}

std::vector<GradedVertex> graded_vertices(std::span<const Vec2> cage, const MeshOptions& options,
                                          const RefinementState& state) {
  const double orientation = signed_area(cage) > 0.0 ? 1.0 : -1.0;
  const std::size_t n = cage.size();
  std::vector<GradedVertex> graded(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e_in = cage[i] - cage[(i + n - 1) % n];
    const Vec2 e_out = cage[(i + 1) % n] - cage[i];
    // Interior angle: π minus the turning angle measured in the cage's own orientation.
    const double theta =
        std::numbers::pi - orientation * std::atan2(cross(e_in, e_out), dot(e_in, e_out));
    graded[i].position = cage[i];
    graded[i].reach = state.near_radius + (state.spacing - state.near_size) / state.grade;
    if (options.grade_reflex_vertices && theta > std::numbers::pi + 1e-9) {
      graded[i].reflex_exponent = 1.0 - std::numbers::pi / theta;
    }
  }
  return graded;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return length(p - (a + t * d));
}

bool inside_polygon(std::span<const Vec2> cage, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = cage.size() - 1; i < cage.size(); j = i++) {
    const Vec2 a = cage[i], b = cage[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

// Seeds the domain with an equilateral lattice of edge 0.95·spacing, kept half a lattice step
// away from every constraint and out of the graded zones around cage vertices. Delaunay
// refinement from scratch meets the size bound with edges well below it; the lattice meets it
// with fewer vertices (measured 113k → 79k, 1920×1080 exterior, 32-vertex star, spacing 8)
// and the mesher only fills the boundary strips and graded zones (≈3× faster). Inserted row
// by row (serpentine, each insertion hinted by the last) so the result is deterministic —
// CGAL's range insert shuffles randomly.
void insert_lattice(Triangulation& cdt, std::span<const Vec2> cage, Vec2 lo, Vec2 hi, bool exterior,
                    const RefinementState& state) {
  const double step = 0.95 * state.spacing;
  const double row = step * std::sqrt(3.0) / 2.0;
  const double margin = 0.5 * step;
  const int rows = static_cast<int>(std::floor((hi.y - lo.y - 2.0 * margin) / row)) + 1;
  const int columns = static_cast<int>(std::floor((hi.x - lo.x - 2.0 * margin) / step)) + 1;
  if (rows < 1 || columns < 1) return;
  // Centre the lattice so the leftover strips on opposite sides match.
  const Vec2 origin{lo.x + 0.5 * (hi.x - lo.x - (columns - 1) * step),
                    lo.y + 0.5 * (hi.y - lo.y - (rows - 1) * row)};
  FaceHandle hint;
  for (int r = 0; r < rows; ++r) {
    const double shift = (r % 2) ? 0.5 * step : 0.0;
    for (int k = 0; k < columns; ++k) {
      const int c = (r % 2) ? columns - 1 - k : k;
      const Vec2 p{origin.x + c * step + shift - 0.25 * step, origin.y + r * row};
      if (p.x < lo.x + margin || p.x > hi.x - margin) continue;
      if (!exterior && !inside_polygon(cage, p)) continue;
      if (state.size_target(p, p, p) < state.spacing) continue;  // graded zone
      bool near_edge = false;
      for (std::size_t i = 0; i < cage.size() && !near_edge; ++i) {
        near_edge = distance_to_segment(p, cage[i], cage[(i + 1) % cage.size()]) < margin;
      }
      if (near_edge) continue;
      hint = cdt.insert(Point(p.x, p.y), hint)->face();
    }
  }
}

// Marks both sides of every triangulation edge that lies on cage edge j.
void mark_cage_edges(Triangulation& cdt, ConstraintId cid) {
  VertexHandle previous;
  for (VertexHandle v : cdt.vertices_in_constraint(cid)) {
    if (previous != VertexHandle()) {
      FaceHandle f;
      int i = 0;
      if (cdt.is_edge(previous, v, f, i)) {
        f->info().on_cage[i] = true;
        const FaceHandle g = f->neighbor(i);
        g->info().on_cage[g->index(f)] = true;
      }
    }
    previous = v;
  }
}

// Inside/outside the cage for every face: parity of cage edges crossed from the infinite face.
void classify_faces(Triangulation& cdt) {
  std::deque<FaceHandle> queue;
  cdt.infinite_face()->info().inside_cage = 0;
  queue.push_back(cdt.infinite_face());
  while (!queue.empty()) {
    const FaceHandle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const FaceHandle g = f->neighbor(i);
      if (g->info().inside_cage >= 0) continue;
      g->info().inside_cage =
          static_cast<signed char>(f->info().inside_cage ^ (f->info().on_cage[i] ? 1 : 0));
      queue.push_back(g);
    }
  }
}

// Interleaves the bits of two 16-bit numbers (a Morton / Z-order key).
std::uint32_t morton_key(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xFFFF;
    v = (v | (v << 8)) & 0x00FF00FF;
    v = (v | (v << 4)) & 0x0F0F0F0F;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

// Renumbers vertices (after the n cage vertices) and triangles in Z-order of their positions.
// CGAL's own order is spatially incoherent; per frame, neighbouring triangles are then read
// from neighbouring memory, which keeps rasterization and sampling in cache.
void reorder_spatially(RestMesh& mesh, int n) {
  Vec2 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (Vec2 v : mesh.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  const double sx = 65535.0 / std::max(hi.x - lo.x, 1e-300);
  const double sy = 65535.0 / std::max(hi.y - lo.y, 1e-300);
  auto key_of = [&](Vec2 p) {
    return morton_key(std::uint32_t((p.x - lo.x) * sx), std::uint32_t((p.y - lo.y) * sy));
  };

  const std::size_t vertex_count = mesh.vertices.size();
  std::vector<int> order(vertex_count);
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::uint32_t> vertex_keys(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) vertex_keys[v] = key_of(mesh.vertices[v]);
  std::stable_sort(order.begin() + n, order.end(),
                   [&](int a, int b) { return vertex_keys[a] < vertex_keys[b]; });
  std::vector<int> new_index(vertex_count);
  std::vector<Vec2> vertices(vertex_count);
  std::vector<CageLocation> locations(vertex_count);
  for (std::size_t k = 0; k < vertex_count; ++k) {
    new_index[order[k]] = int(k);
    vertices[k] = mesh.vertices[order[k]];
    locations[k] = mesh.cage_location[order[k]];
  }
  mesh.vertices = std::move(vertices);
  mesh.cage_location = std::move(locations);

  const std::size_t triangle_count = mesh.triangles.size();
  std::vector<std::uint32_t> triangle_keys(triangle_count);
  for (std::size_t t = 0; t < triangle_count; ++t) {
    auto& tri = mesh.triangles[t];
    for (int& v : tri) v = new_index[v];
    triangle_keys[t] = key_of((1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] +
                                             mesh.vertices[tri[2]]));
  }
  std::vector<int> triangle_order(triangle_count);
  std::iota(triangle_order.begin(), triangle_order.end(), 0);
  std::stable_sort(triangle_order.begin(), triangle_order.end(),
                   [&](int a, int b) { return triangle_keys[a] < triangle_keys[b]; });
  std::vector<std::array<int, 3>> triangles(triangle_count);
  std::vector<bool> inside(triangle_count);
  for (std::size_t k = 0; k < triangle_count; ++k) {
    triangles[k] = mesh.triangles[triangle_order[k]];
    inside[k] = mesh.inside_cage[triangle_order[k]];
  }
  mesh.triangles = std::move(triangles);
  mesh.inside_cage = std::move(inside);
}

}  // namespace


RestMesh build_rest_mesh(std::span<const Vec2> cage, const MeshOptions& options) {
  validate(cage, options);
  const int n = static_cast<int>(cage.size());

  // Insertion order is fixed (cage vertices, rectangle corners, cage edges, rectangle edges),
  // so CGAL's containers, and therefore the output, are identical for identical input.
  Triangulation cdt;
  std::vector<VertexHandle> cage_vertices(n);
  for (int j = 0; j < n; ++j) {
    cage_vertices[j] = cdt.insert(Point(cage[j].x, cage[j].y));
  }
  std::vector<ConstraintId> cage_constraints(n);
  for (int j = 0; j < n; ++j) {
    cage_constraints[j] = cdt.insert_constraint(cage_vertices[j], cage_vertices[(j + 1) % n]);
  }
  Vec2 domain_lo = cage[0], domain_hi = cage[0];
  for (Vec2 v : cage) {
    domain_lo = {std::min(domain_lo.x, v.x), std::min(domain_lo.y, v.y)};
    domain_hi = {std::max(domain_hi.x, v.x), std::max(domain_hi.y, v.y)};
  }
  if (options.include_exterior) {
    Vec2 lo{std::min(options.domain_min.x, options.domain_max.x),
            std::min(options.domain_min.y, options.domain_max.y)};
    Vec2 hi{std::max(options.domain_min.x, options.domain_max.x),
            std::max(options.domain_min.y, options.domain_max.y)};
    for (Vec2 v : cage) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
    }
    const std::array<VertexHandle, 4> corners{
        cdt.insert(Point(lo.x, lo.y)), cdt.insert(Point(hi.x, lo.y)), cdt.insert(Point(hi.x, hi.y)),
        cdt.insert(Point(lo.x, hi.y))};
    // The rectangle contains the cage, so its sides can only touch cage vertices or overlap
    // cage edges — neither needs a constructed intersection point.
    for (int k = 0; k < 4; ++k) cdt.insert_constraint(corners[k], corners[(k + 1) % 4]);
    domain_lo = lo;
    domain_hi = hi;
  }

  RefinementState state;
  state.spacing = options.spacing;
  state.min_spacing = std::min(options.min_spacing, options.spacing);
  state.near_size = std::max(options.spacing / 4.0, state.min_spacing);
  state.near_radius = 2.0 * options.spacing;
  state.reflex_floor = std::max(options.spacing / 16.0, state.min_spacing);
  state.graded = graded_vertices(cage, options, state);
  insert_lattice(cdt, cage, domain_lo, domain_hi, options.include_exterior, state);

  // Phase 1: shape + graded size. Phase 2 adds the coordinate error, evaluated once per face
  // of the already fine mesh rather than on every transient face of phase 1.
  RestMeshCriteria criteria(&state);
  Mesher mesher(cdt, criteria);
  // No seeds: the domain is every face not reachable from the infinite face without crossing
  // a constraint — the cage interior, or the whole rectangle with include_exterior.
  mesher.init();
  mesher.refine_mesh();
  if (options.coordinates) {
    state.check_coordinates = true;
    state.coordinates = &options.coordinates;
    state.tolerance = options.tolerance;
    state.n = n;
    state.scratch.assign(n, 0.0);
    state.vertex_coordinates.reserve(std::size_t(cdt.number_of_vertices()) * 2 * n);
    mesher.set_criteria(criteria, /*recalculate_bad_faces=*/true);
    mesher.refine_mesh();
  }

  for (int j = 0; j < n; ++j) mark_cage_edges(cdt, cage_constraints[j]);
  classify_faces(cdt);

  RestMesh mesh;
  // Vertex order: cage vertices first (index j = cage[j]), then CGAL's iteration order.
  for (int j = 0; j < n; ++j) {
    cage_vertices[j]->info().index = j;
    mesh.vertices.push_back(cage[j]);  // exact input coordinates
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      VertexInfo& info = f->vertex(k)->info();
      if (info.index < 0) {
        info.index = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(to_vec2(f->vertex(k)->point()));
      }
      triangle[k] = info.index;
    }
    // CGAL faces are counter-clockwise in its (x, y) frame: cross(b − a, c − a) > 0.
    mesh.triangles.push_back(triangle);
    mesh.inside_cage.push_back(f->info().inside_cage == 1);
  }

  // Boundary nodes: walk each cage edge's constraint, whose vertices are known to lie on it.
  mesh.cage_location.assign(mesh.vertices.size(), CageLocation{});
  for (int j = 0; j < n; ++j) {
    const Vec2 a = cage[j];
    const Vec2 d = cage[(j + 1) % n] - a;
    for (VertexHandle v : cdt.vertices_in_constraint(cage_constraints[j])) {
      const int index = v->info().index;
      if (v == cage_vertices[(j + 1) % n] || index < 0) continue;
      CageLocation& location = mesh.cage_location[index];
      location.edge = j;
      location.t = v == cage_vertices[j]
                       ? 0.0
                       : std::clamp(dot(mesh.vertices[index] - a, d) / dot(d, d), 0.0, 1.0);
    }
  }
  reorder_spatially(mesh, n);
  return mesh;
}

}  // namespace morphox
