#include "renderer/deform/coordinate_table.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/affine_fit.h"
#include "core/parallel.h"
#include "renderer/coordinates/green.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/deform/green_map.h"

namespace morphox {

CoordinateTable build_green_point_coordinates(std::span<const Vec2> cage,
                                              std::span<const Vec2> points,
                                              std::span<const CageLocation> locations,
                                              std::span<const int> branches) {
  if (locations.size() != points.size() || branches.size() != points.size()) {
    throw std::invalid_argument("build_green_point_coordinates: one location and branch per point");
  }
  CoordinateTable table;
  table.method = CoordinateMethod::green;
  table.point_count = points.size();
  table.cage_size = cage.size();
  table.points.assign(points.begin(), points.end());
  const std::size_t n = cage.size();
  table.phi.assign(points.size() * n, 0.0f);
  table.psi.assign(points.size() * n, 0.0f);
  parallel_for_blocks(0, points.size(), 512, [&](std::size_t begin, std::size_t end) {
    std::vector<double> phi(n), psi(n);
    for (std::size_t p = begin; p < end; ++p) {
      green_branch_coordinates(cage, points[p], locations[p], branches[p], phi, psi);
      std::copy(phi.begin(), phi.end(), table.phi.begin() + std::ptrdiff_t(p * n));
      std::copy(psi.begin(), psi.end(), table.psi.begin() + std::ptrdiff_t(p * n));
    }
  });
  return table;
}

CoordinateTable build_point_coordinates(CoordinateMethod method, std::span<const Vec2> cage,
                                        std::span<const Vec2> points) {
  if (method == CoordinateMethod::green) {
    const std::vector<CageLocation> locations(points.size());
    const std::vector<int> branches(points.size(), kGreenInterior);
    return build_green_point_coordinates(cage, points, locations, branches);
  }
  if (method != CoordinateMethod::mean_value) {
    throw std::invalid_argument(
        "build_point_coordinates: only mean-value and green are evaluated per point");
  }
  CoordinateTable table;
  table.method = method;
  table.point_count = points.size();
  table.cage_size = cage.size();
  table.points.assign(points.begin(), points.end());
  table.phi.assign(points.size() * cage.size(), 0.0f);
  const std::size_t n = cage.size();
  parallel_for_blocks(0, points.size(), 1024, [&](std::size_t begin, std::size_t end) {
    std::vector<double> c(n);
    for (std::size_t p = begin; p < end; ++p) {
      mean_value_coordinates(cage, points[p], c);
      std::copy(c.begin(), c.end(), table.phi.begin() + std::ptrdiff_t(p * n));
    }
  });
  return table;
}

std::size_t coordinate_table_bytes(CoordinateMethod method, std::size_t points,
                                   std::size_t cage_size) {
  const std::size_t arrays = method == CoordinateMethod::green ? 2 : 1;
  return arrays * points * cage_size * sizeof(float);
}

namespace {

// The pose's least-squares affine fit to the rest cage; none for the rest pose itself (so that
// it comes back bit for bit) or a degenerate fit.
std::optional<AffineFit> pose_affine_fit(std::span<const Vec2> rest, std::span<const Vec2> pose) {
  if (rest.size() < 3 || std::equal(rest.begin(), rest.end(), pose.begin(),
                                    [](Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; })) {
    return std::nullopt;
  }
  return fit_affine(rest, pose);
}

}  // namespace

void deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                   std::span<const Vec2> pose, std::span<Vec2> out) {
  const std::size_t n = table.cage_size;
  if (rest.size() != n || pose.size() != n || out.size() != table.point_count ||
      table.points.size() != table.point_count) {
    throw std::invalid_argument("deform_points: sizes do not match the coordinate table");
  }
  const bool green = table.method == CoordinateMethod::green;
  // Mean value and harmonic coordinates reproduce affine maps (Σ c_i = 1, Σ c_i rest_i = X), so
  // the pose's best affine fit A is applied to the points in double and the float table only
  // carries the rest, pose_i − A(rest_i): translations, rotations and scales come out exact
  // whatever the table's rounding. Green reproduces similarities only, so it keeps A = identity.
  const std::optional<AffineFit> affine = green ? std::nullopt : pose_affine_fit(rest, pose);
  auto fit = [&](Vec2 x) { return affine ? (*affine)(x) : x; };
  // Displacements of the vertices (and, for Green, of the scaled edge normals).
  std::vector<Vec2> moved(n), moved_normals(green ? n : 0);
  for (std::size_t i = 0; i < n; ++i) moved[i] = pose[i] - fit(rest[i]);
  if (green) {
    std::vector<Vec2> rest_normals(n);
    green_scaled_normals(rest, rest, rest_normals);
    green_scaled_normals(rest, pose, moved_normals);
    for (std::size_t j = 0; j < n; ++j) moved_normals[j] -= rest_normals[j];
  }
  parallel_for_blocks(0, table.point_count, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const float* c = table.phi.data() + p * n;
      double x = 0.0, y = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        x += double(c[i]) * moved[i].x;
        y += double(c[i]) * moved[i].y;
      }
      if (green) {
        const float* d = table.psi.data() + p * n;
        for (std::size_t j = 0; j < n; ++j) {
          x += double(d[j]) * moved_normals[j].x;
          y += double(d[j]) * moved_normals[j].y;
        }
      }
      out[p] = fit(table.points[p]) + Vec2{x, y};
    }
  });
}

}  // namespace morphox
