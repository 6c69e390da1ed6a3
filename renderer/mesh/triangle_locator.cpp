#include "renderer/mesh/triangle_locator.h"

#include <algorithm>
#include <cmath>

namespace morphox {
namespace {

struct Box {
  Vec2 lo, hi;
};

Box triangle_box(const RestMesh& mesh, const std::array<int, 3>& tri) {
  Box b{mesh.vertices[tri[0]], mesh.vertices[tri[0]]};
  for (int k = 1; k < 3; ++k) {
    const Vec2 v = mesh.vertices[tri[k]];
    b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y)};
    b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y)};
  }
  return b;
}

}  // namespace

TriangleLocator::TriangleLocator(const RestMesh& mesh, bool inside_only) : mesh_(mesh) {
  std::vector<std::uint32_t> indexed;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!inside_only || mesh.inside_cage[t]) indexed.push_back(std::uint32_t(t));
  }
  if (indexed.empty()) return;
  Box all = triangle_box(mesh, mesh.triangles[indexed[0]]);
  for (std::uint32_t t : indexed) {
    const Box b = triangle_box(mesh, mesh.triangles[t]);
    all.lo = {std::min(all.lo.x, b.lo.x), std::min(all.lo.y, b.lo.y)};
    all.hi = {std::max(all.hi.x, b.hi.x), std::max(all.hi.y, b.hi.y)};
  }
  // About two triangles per cell.
  const double w = std::max(all.hi.x - all.lo.x, 1e-300), h = std::max(all.hi.y - all.lo.y, 1e-300);
  cell_ = std::sqrt(2.0 * w * h / double(indexed.size()));
  columns_ = std::clamp(int(std::ceil(w / cell_)), 1, 1 << 14);
  rows_ = std::clamp(int(std::ceil(h / cell_)), 1, 1 << 14);
  cell_ = std::max(w / columns_, h / rows_) * (1.0 + 1e-9);
  origin_ = all.lo;
  auto cell_range = [&](const Box& b, int& c0, int& c1, int& r0, int& r1) {
    c0 = std::clamp(int(std::floor((b.lo.x - origin_.x) / cell_)), 0, columns_ - 1);
    c1 = std::clamp(int(std::floor((b.hi.x - origin_.x) / cell_)), 0, columns_ - 1);
    r0 = std::clamp(int(std::floor((b.lo.y - origin_.y) / cell_)), 0, rows_ - 1);
    r1 = std::clamp(int(std::floor((b.hi.y - origin_.y) / cell_)), 0, rows_ - 1);
  };
  std::vector<std::uint32_t> counts(std::size_t(rows_) * columns_ + 1, 0);
  for (std::uint32_t t : indexed) {
    int c0, c1, r0, r1;
    cell_range(triangle_box(mesh, mesh.triangles[t]), c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) ++counts[std::size_t(r) * columns_ + c + 1];
  }
  for (std::size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  cell_start_ = counts;
  cell_items_.resize(counts.back());
  for (std::uint32_t t : indexed) {  // increasing t: each cell's list is sorted
    int c0, c1, r0, r1;
    cell_range(triangle_box(mesh, mesh.triangles[t]), c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) cell_items_[counts[std::size_t(r) * columns_ + c]++] = t;
  }
}

TriangleLocation TriangleLocator::locate(Vec2 p) const {
  TriangleLocation result;
  if (columns_ == 0 || !std::isfinite(p.x) || !std::isfinite(p.y)) return result;
  const double fc = std::floor((p.x - origin_.x) / cell_),
               fr = std::floor((p.y - origin_.y) / cell_);
  // Points up to a cell outside the grid may still be within the boundary tolerance of a
  // triangle in the nearest cell; anything further is outside every triangle.
  if (fc < -1.0 || fr < -1.0 || fc > double(columns_) || fr > double(rows_)) return result;
  const int cc = std::clamp(int(fc), 0, columns_ - 1), rr = std::clamp(int(fr), 0, rows_ - 1);
  const std::size_t cell = std::size_t(rr) * columns_ + cc;
  double best_violation = 0.0;
  for (std::uint32_t i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
    const std::uint32_t t = cell_items_[i];
    const auto& tri = mesh_.triangles[t];
    const Vec2 a = mesh_.vertices[tri[0]], b = mesh_.vertices[tri[1]], d = mesh_.vertices[tri[2]];
    const double area = cross(b - a, d - a);
    if (!(area > 0.0)) continue;
    const std::array<double, 3> lambda{cross(b - p, d - p) / area, cross(d - p, a - p) / area,
                                       cross(a - p, b - p) / area};
    const double smallest = std::min({lambda[0], lambda[1], lambda[2]});
    if (smallest >= 0.0) {
      result.triangle = int(t);
      result.barycentric = lambda;
      return result;
    }
    // Tolerance relative to the triangle's size: distance ≈ −smallest × height.
    const Box box = triangle_box(mesh_, tri);
    const double size = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
    const double height = area / std::max(length(b - a), std::max(length(d - b), length(a - d)));
    const double violation = -smallest * height / size;
    if (violation <= 1e-12 && (result.triangle < 0 || violation < best_violation)) {
      best_violation = violation;
      result.triangle = int(t);
      std::array<double, 3> clamped{std::max(lambda[0], 0.0), std::max(lambda[1], 0.0),
                                    std::max(lambda[2], 0.0)};
      const double sum = clamped[0] + clamped[1] + clamped[2];
      for (double& l : clamped) l /= sum;
      result.barycentric = clamped;
    }
  }
  return result;
}

}  // namespace morphox
