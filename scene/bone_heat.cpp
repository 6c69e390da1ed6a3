#include "scene/bone_heat.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/geometry.h"
#include "core/polygon.h"
#include "scene/arap_interpolation.h"

namespace morphox {
namespace {

constexpr double kExtentDivisions = 48.0;
constexpr std::size_t kMaxTriangles = 12000;

Vec2 closest_on_segment(const BoneSegment& bone, Vec2 p) {
  const Vec2 d = bone.tail - bone.head;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(p - bone.head, d) / dd, 0.0, 1.0) : 0.0;
  return bone.head + t * d;
}

// Whether the open segments (a, b) and (c, d) cross or touch.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
         ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

// Whether q is seen from p inside the polygon: the segment crosses no edge and its midpoint
// is inside (p may lie on the boundary).
bool visible(std::span<const Vec2> polygon, Vec2 p, Vec2 q) {
  const std::size_t n = polygon.size();
  if (length(q - p) == 0.0) return true;
  if (!point_in_polygon(polygon, 0.5 * (p + q))) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (segments_meet(p, q, polygon[i], polygon[(i + 1) % n])) return false;
  }
  return true;
}

}  // namespace

HeatMesh heat_mesh(std::span<const Vec2> polygon) {
  HeatMesh mesh;
  mesh.vertices.assign(polygon.begin(), polygon.end());
  mesh.triangles = ear_clip_triangulation(polygon);
  const auto [lo, hi] = bounding_box(polygon);
  const double target = std::max(hi.x - lo.x, hi.y - lo.y) / kExtentDivisions;
  auto longest = [&] {
    double l = 0.0;
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        l = std::max(l, length(mesh.vertices[t[k]] - mesh.vertices[t[(k + 1) % 3]]));
      }
    }
    return l;
  };
  while (longest() > target && 4 * mesh.triangles.size() <= kMaxTriangles) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, added] = midpoints.try_emplace(key, int(mesh.vertices.size()));
      if (added) mesh.vertices.push_back(0.5 * (mesh.vertices[a] + mesh.vertices[b]));
      return it->second;
    };
    std::vector<std::array<int, 3>> split;
    split.reserve(4 * mesh.triangles.size());
    for (const auto& [a, b, c] : mesh.triangles) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      split.push_back({a, ab, ca});
      split.push_back({ab, b, bc});
      split.push_back({ca, bc, c});
      split.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(split);
  }
  return mesh;
}

VertexBoneWeights bone_heat_weights(const HeatMesh& mesh, std::span<const Vec2> polygon,
                                    std::span<const BoneSegment> bones) {
  const std::size_t n = mesh.vertices.size();
  const std::size_t bone_count = bones.size();
  VertexBoneWeights out(n);
  if (bone_count == 0) return out;

  // Per vertex: the nearest bone by distance (the fallback) and the nearest visible one(s).
  std::vector<std::size_t> nearest(n, 0);
  std::vector<double> heat(n, 0.0);
  std::vector<std::vector<std::size_t>> seen(n);
  const auto [lo, hi] = bounding_box(polygon);
  const double floor = 1e-3 * std::max(hi.x - lo.x, hi.y - lo.y) / kExtentDivisions;
  std::vector<std::pair<double, std::size_t>> by_distance(bone_count);
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 p = mesh.vertices[j];
    for (std::size_t b = 0; b < bone_count; ++b) {
      by_distance[b] = {length(closest_on_segment(bones[b], p) - p), b};
    }
    std::sort(by_distance.begin(), by_distance.end());
    nearest[j] = by_distance[0].second;
    // The nearest visible bone, and any as near (a vertex at a joint shares their heat).
    double d0 = -1.0;
    for (const auto& [d, b] : by_distance) {
      if (d0 >= 0.0 && d > d0 * (1.0 + 1e-9) + 1e-12) break;
      if (!visible(polygon, p, closest_on_segment(bones[b], p))) continue;
      if (d0 < 0.0) d0 = d;
      seen[j].push_back(b);
    }
    heat[j] = d0;  // the distance, turned into heat below
  }

  // Cotangent stiffness K and lumped mass M.
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> mass(n, 0.0);
  for (const auto& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const double area2 = std::abs(cross(b - a, c - a));
    if (area2 <= 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      // cot of the angle at o, opposite edge i–j.
      const Vec2 u = mesh.vertices[i] - mesh.vertices[o], v = mesh.vertices[j] - mesh.vertices[o];
      const double w = 0.5 * dot(u, v) / area2;
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
      mass[t[k]] += area2 / 6.0;
    }
  }
  bool any_heat = false;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n), Eigen::Index(bone_count));
  for (std::size_t j = 0; j < n; ++j) {
    if (seen[j].empty()) continue;
    const double d = std::max(heat[j], floor);
    const double mh = mass[j] / (d * d);
    entries.emplace_back(int(j), int(j), mh);
    for (std::size_t b : seen[j])
      rhs(Eigen::Index(j), Eigen::Index(b)) += mh / double(seen[j].size());
    any_heat = any_heat || mh > 0.0;
  }
  Eigen::MatrixXd w;
  bool solved = false;
  if (any_heat) {
    const auto size = static_cast<Eigen::Index>(n);
    Eigen::SparseMatrix<double> a(size, size);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
    if (solver.info() == Eigen::Success) {
      w = solver.solve(rhs);
      solved = solver.info() == Eigen::Success && w.allFinite();
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    double sum = 0.0;
    if (solved) {
      for (std::size_t b = 0; b < bone_count; ++b) {
        // The solve's small negative undershoots (obtuse triangles) are dropped.
        const double x = w(Eigen::Index(j), Eigen::Index(b));
        if (x > 1e-9) {
          out[j].push_back({b, x});
          sum += x;
        }
      }
    }
    if (!(sum > 0.0)) {
      out[j] = {{nearest[j], 1.0}};
      continue;
    }
    for (BoneWeight& bw : out[j]) bw.weight /= sum;
  }
  return out;
}

VertexBoneWeights bone_heat_weights(std::span<const Vec2> polygon,
                                    std::span<const BoneSegment> bones) {
  VertexBoneWeights all = bone_heat_weights(heat_mesh(polygon), polygon, bones);
  all.resize(polygon.size());
  return all;
}

}  // namespace morphox
