#include "renderer/mesh/spatial_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "renderer/mesh/rest_mesh.h"

namespace morphox::mesh_detail {
namespace {

TEST(MortonKey, InterleavesTheBits) {
  EXPECT_EQ(morton_key(0, 0), 0u);
  EXPECT_EQ(morton_key(1, 0), 1u);
  EXPECT_EQ(morton_key(0, 1), 2u);
  EXPECT_EQ(morton_key(3, 0), 5u);
  EXPECT_EQ(morton_key(0xFFFF, 0xFFFF), 0xFFFFFFFFu);
  EXPECT_EQ(morton_key(0xFFFF, 0), 0x55555555u);
  EXPECT_EQ(morton_key(0x1FFFF, 0), 0x55555555u);  // only the low 16 bits count
  // Z-order: the four cells of a 2×2 block come before the next block.
  EXPECT_LT(morton_key(1, 1), morton_key(2, 0));
}

// A small triangulated grid with its cage (the 4 corners, fixed), in scrambled order.
RestMesh scrambled_grid(int cells) {
  RestMesh mesh;
  const int side = cells + 1;
  auto id = [&](int x, int y) { return y * side + x; };
  std::vector<Vec2> grid(std::size_t(side * side));
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) grid[id(x, y)] = {10.0 * x, 7.0 * y};
  }
  // Output order: the corners first, then the rest in reverse.
  std::vector<int> order = {id(0, 0), id(cells, 0), id(cells, cells), id(0, cells)};
  for (int v = side * side - 1; v >= 0; --v) {
    if (std::find(order.begin(), order.begin() + 4, v) == order.begin() + 4) order.push_back(v);
  }
  std::vector<int> index(grid.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    index[order[k]] = int(k);
    mesh.vertices.push_back(grid[order[k]]);
    mesh.cage_location.push_back({k < 4 ? int(k) : -1, 0.0});
  }
  for (int y = cells - 1; y >= 0; --y) {
    for (int x = cells - 1; x >= 0; --x) {
      const int a = index[id(x, y)], b = index[id(x + 1, y)];
      const int c = index[id(x + 1, y + 1)], d = index[id(x, y + 1)];
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
      mesh.inside_cage.push_back((x + y) % 2 == 0);
      mesh.inside_cage.push_back(x % 3 == 0);
    }
  }
  return mesh;
}

// A triangle as its corner positions, rotated to start at its smallest corner (keeps the
// orientation).
std::array<std::pair<double, double>, 3> corners(const RestMesh& mesh, std::array<int, 3> t) {
  std::array<std::pair<double, double>, 3> p;
  for (int i = 0; i < 3; ++i) p[i] = {mesh.vertices[t[i]].x, mesh.vertices[t[i]].y};
  std::rotate(p.begin(), std::min_element(p.begin(), p.end()), p.end());
  return p;
}

TEST(SpatialOrder, IsAPermutationThatKeepsTheTrianglesAndTheFixedVertices) {
  const RestMesh before = scrambled_grid(12);
  RestMesh after = before;
  reorder_spatially(after, 4);

  // The same vertices (with their cage locations), the first 4 in place.
  ASSERT_EQ(after.vertices.size(), before.vertices.size());
  std::map<std::pair<double, double>, int> location_before;
  for (std::size_t v = 0; v < before.vertices.size(); ++v) {
    location_before[{before.vertices[v].x, before.vertices[v].y}] = before.cage_location[v].edge;
  }
  std::set<std::pair<double, double>> seen;
  for (std::size_t v = 0; v < after.vertices.size(); ++v) {
    const std::pair<double, double> p{after.vertices[v].x, after.vertices[v].y};
    EXPECT_TRUE(seen.insert(p).second);
    ASSERT_EQ(location_before.count(p), 1u);
    EXPECT_EQ(after.cage_location[v].edge, location_before[p]);
  }
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(after.vertices[v], before.vertices[v]);
    EXPECT_EQ(after.cage_location[v].edge, v);
  }

  // The same triangles by position, same orientation, same inside flag.
  ASSERT_EQ(after.triangles.size(), before.triangles.size());
  ASSERT_EQ(after.inside_cage.size(), before.inside_cage.size());
  std::map<std::array<std::pair<double, double>, 3>, bool> triangles_before;
  for (std::size_t t = 0; t < before.triangles.size(); ++t) {
    triangles_before[corners(before, before.triangles[t])] = before.inside_cage[t];
  }
  std::set<std::array<std::pair<double, double>, 3>> triangles_seen;
  for (std::size_t t = 0; t < after.triangles.size(); ++t) {
    for (int v : after.triangles[t]) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, int(after.vertices.size()));
    }
    const auto key = corners(after, after.triangles[t]);
    EXPECT_TRUE(triangles_seen.insert(key).second);
    ASSERT_EQ(triangles_before.count(key), 1u);
    EXPECT_EQ(bool(after.inside_cage[t]), triangles_before[key]);
  }
}

TEST(SpatialOrder, FollowsTheMortonKeysOfPositionsAndCentroids) {
  RestMesh mesh = scrambled_grid(9);
  reorder_spatially(mesh, 4);
  Vec2 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (Vec2 v : mesh.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  auto key_of = [&](Vec2 p) {
    return morton_key(std::uint32_t((p.x - lo.x) * (65535.0 / (hi.x - lo.x))),
                      std::uint32_t((p.y - lo.y) * (65535.0 / (hi.y - lo.y))));
  };
  for (std::size_t v = 5; v < mesh.vertices.size(); ++v) {
    EXPECT_LE(key_of(mesh.vertices[v - 1]), key_of(mesh.vertices[v]));
  }
  for (std::size_t t = 1; t < mesh.triangles.size(); ++t) {
    auto centroid = [&](std::size_t k) {
      const auto& tri = mesh.triangles[k];
      return (1.0 / 3.0) * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]);
    };
    EXPECT_LE(key_of(centroid(t - 1)), key_of(centroid(t)));
  }
}

}  // namespace
}  // namespace morphox::mesh_detail
