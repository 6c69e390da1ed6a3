#include "renderer/deform/green_map.h"

#include <algorithm>
#include <complex>
#include <stdexcept>

#include "core/polygon.h"
#include "renderer/coordinates/green.h"

namespace morphox {
namespace {

constexpr std::size_t kMaxStackCage = 256;

std::size_t next_index(std::size_t i, std::size_t n) {
  return i + 1 == n ? 0 : i + 1;
}

// True if the cage point `location` lies on edge j (its endpoints included).
bool on_edge(CageLocation location, std::size_t j, std::size_t n) {
  const std::size_t e = std::size_t(location.edge);
  return e == j || (location.t == 0.0 && e == next_index(j, n));
}

// Adds `sign` × the similarity through edge `edge` at eta (the jump of the raw map across it).
void add_edge_term(std::span<const Vec2> cage, std::size_t edge, Vec2 eta, double sign,
                   std::span<double> phi, std::span<double> psi) {
  const std::size_t n = cage.size();
  if (sign > 0.0) {
    green_extend_through_open_edge(cage, edge, eta, phi, psi);
    return;
  }
  // green_extend_through_open_edge only adds; subtract by adding to zeros and negating.
  double phi_term[kMaxStackCage] = {}, psi_term[kMaxStackCage] = {};
  std::vector<double> heap_phi, heap_psi;
  std::span<double> tp(phi_term, n), ts(psi_term, n);
  if (n > kMaxStackCage) {
    heap_phi.assign(n, 0.0);
    heap_psi.assign(n, 0.0);
    tp = heap_phi;
    ts = heap_psi;
  }
  green_extend_through_open_edge(cage, edge, eta, tp, ts);
  const std::size_t k = next_index(edge, n);
  phi[edge] -= tp[edge];
  phi[k] -= tp[k];
  psi[edge] -= ts[edge];
}

// The lowest-indexed open edge whose exit region holds the exterior point eta.
int exterior_branch(std::span<const Vec2> cage, std::span<const int> open_edges, Vec2 eta) {
  int best = kGreenNotDrawn;
  for (int j : open_edges) {
    if ((best == kGreenNotDrawn || j < best) &&
        green_in_open_edge_exit_region(cage, std::size_t(j), eta)) {
      best = j;
    }
  }
  return best;
}

}  // namespace

int green_branch(std::span<const Vec2> cage, std::span<const int> open_edges, Vec2 eta) {
  if (point_in_polygon(cage, eta)) return kGreenInterior;
  return exterior_branch(cage, open_edges, eta);
}

void green_branch_coordinates(std::span<const Vec2> cage, Vec2 eta, CageLocation location,
                              int branch, std::span<double> phi, std::span<double> psi) {
  if (branch == kGreenNotDrawn) {
    // Vertices only undrawn triangles use: skipping them halves a partial cage's precompute.
    std::fill(phi.begin(), phi.end(), 0.0);
    std::fill(psi.begin(), psi.end(), 0.0);
    return;
  }
  green_coordinates(cage, eta, phi, psi);
  const std::size_t n = cage.size();
  if (location.edge >= 0) {
    // Green coordinates jump across the cage, and a vertex inserted on an edge may sit an ulp
    // outside it: Σφ tells the side (1 inside, 0 outside), and the jump puts it back inside.
    double sum = 0.0;
    for (double value : phi) sum += value;
    if (sum < 0.5) add_edge_term(cage, std::size_t(location.edge), eta, +1.0, phi, psi);
    if (branch < 0 || on_edge(location, std::size_t(branch), n)) return;
    // On a closed edge seen from the region beyond open edge `branch`: the exterior limit.
    add_edge_term(cage, std::size_t(location.edge), eta, -1.0, phi, psi);
  }
  if (branch >= 0) green_extend_through_open_edge(cage, std::size_t(branch), eta, phi, psi);
}

void green_scaled_normals(std::span<const Vec2> rest, std::span<const Vec2> pose,
                          std::span<Vec2> scaled_normals) {
  const std::size_t n = rest.size();
  if (pose.size() != n || scaled_normals.size() != n) {
    throw std::invalid_argument("green_scaled_normals: sizes differ");
  }
  // green_deform with unit ψ_j on one edge gives s_j n'_j; doing it per edge keeps the sign
  // convention in one place (green.cpp). O(n²) once per frame: negligible next to the mesh.
  std::vector<double> phi(n, 0.0), psi(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    psi[j] = 1.0;
    scaled_normals[j] = green_deform(rest, pose, phi, psi);
    psi[j] = 0.0;
  }
}

Vec2 green_map(std::span<const Vec2> rest, std::span<const Vec2> pose, int branch, Vec2 eta) {
  const std::size_t n = rest.size();
  std::vector<double> phi(n), psi(n);
  green_branch_coordinates(rest, eta, CageLocation{}, branch, phi, psi);
  return green_deform(rest, pose, phi, psi);
}

Jacobian2 green_jacobian(std::span<const Vec2> rest, std::span<const Vec2> pose, int branch,
                         Vec2 eta) {
  std::complex<double> d = green_derivative(rest, pose, eta);
  if (branch >= 0) {
    // The added term is the similarity z ↦ v'_j + (z − v_j)·e'_j/e_j (docs/math.md §3.5).
    const std::size_t j = std::size_t(branch), k = next_index(j, rest.size());
    const Vec2 e = rest[k] - rest[j], e_pose = pose[k] - pose[j];
    d += std::complex<double>{e_pose.x, e_pose.y} / std::complex<double>{e.x, e.y};
  }
  return {d.real(), -d.imag(), d.imag(), d.real()};
}

std::vector<int> green_triangle_branches(const RestMesh& mesh, std::span<const Vec2> cage,
                                         std::span<const int> open_edges) {
  std::vector<int> branches(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.inside_cage[t]) {
      branches[t] = kGreenInterior;
      continue;
    }
    const auto& tri = mesh.triangles[t];
    const Vec2 centroid =
        (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]);
    // Outside the cage by construction (the cage edges are mesh constraints).
    branches[t] = exterior_branch(cage, open_edges, centroid);
  }
  return branches;
}

std::vector<int> split_green_branches(RestMesh& mesh, std::span<const Vec2> cage,
                                      std::span<const int> open_edges) {
  const std::vector<int> branches = green_triangle_branches(mesh, cage, open_edges);
  const std::size_t n = cage.size();
  // The value class of vertex v in a triangle of branch b: b, except on b's own open edge,
  // where the continuation equals the interior map.
  auto value_class = [&](std::size_t v, int b) {
    const CageLocation location = mesh.cage_location[v];
    if (b >= 0 && location.edge >= 0 && on_edge(location, std::size_t(b), n)) {
      return kGreenInterior;
    }
    return b;
  };
  const std::size_t original = mesh.vertices.size();
  std::vector<int> vertex_branch(original, kGreenNotDrawn);
  // Copies made so far of each original vertex, as (class, new index); few vertices have any.
  std::vector<std::vector<std::pair<int, int>>> copies(original);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (branches[t] == kGreenNotDrawn) continue;
    for (int& corner : mesh.triangles[t]) {
      const std::size_t v = std::size_t(corner);
      const int cls = value_class(v, branches[t]);
      if (vertex_branch[v] == kGreenNotDrawn || vertex_branch[v] == cls) {
        vertex_branch[v] = cls;
        continue;
      }
      int index = -1;
      for (const auto& [c, i] : copies[v]) {
        if (c == cls) index = i;
      }
      if (index < 0) {
        index = int(mesh.vertices.size());
        // Copies first: push_back may reallocate under a reference to its own element.
        const Vec2 position = mesh.vertices[v];
        const CageLocation location = mesh.cage_location[v];
        mesh.vertices.push_back(position);
        mesh.cage_location.push_back(location);
        vertex_branch.push_back(cls);
        copies[v].emplace_back(cls, index);
      }
      corner = index;
    }
  }
  return vertex_branch;
}

}  // namespace morphox
