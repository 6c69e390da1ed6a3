#include "renderer/mesh/spatial_order.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/geometry.h"

namespace morphox::mesh_detail {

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

void reorder_spatially(RestMesh& mesh, int fixed) {
  if (mesh.vertices.empty()) return;
  // Named members rather than a structured binding: clang 14 cannot capture bindings in a lambda.
  const Box2 box = bounding_box(mesh.vertices);
  const Vec2 lo = box.lo, hi = box.hi;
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
  std::stable_sort(order.begin() + std::min<std::size_t>(fixed, vertex_count), order.end(),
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
    triangle_keys[t] = key_of(
        (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]));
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

}  // namespace morphox::mesh_detail
