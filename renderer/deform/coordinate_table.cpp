#include "renderer/deform/coordinate_table.h"

#include <stdexcept>
#include <string>
#include <vector>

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
  const std::size_t n = cage.size();
  table.phi.assign(points.size() * n, 0.0);
  table.psi.assign(points.size() * n, 0.0);
  parallel_for_blocks(0, points.size(), 512, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      green_branch_coordinates(cage, points[p], locations[p], branches[p],
                               std::span<double>(table.phi.data() + p * n, n),
                               std::span<double>(table.psi.data() + p * n, n));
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
  table.phi.assign(points.size() * cage.size(), 0.0);
  const std::size_t n = cage.size();
  parallel_for_blocks(0, points.size(), 1024, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      mean_value_coordinates(cage, points[p], std::span<double>(table.phi.data() + p * n, n));
    }
  });
  return table;
}

void deform_points(const CoordinateTable& table, std::span<const Vec2> rest,
                   std::span<const Vec2> pose, std::span<Vec2> out) {
  const std::size_t n = table.cage_size;
  if (rest.size() != n || pose.size() != n || out.size() != table.point_count) {
    throw std::invalid_argument("deform_points: sizes do not match the coordinate table");
  }
  const bool green = table.method == CoordinateMethod::green;
  std::vector<Vec2> scaled_normals(green ? n : 0);
  if (green) green_scaled_normals(rest, pose, scaled_normals);
  parallel_for_blocks(0, table.point_count, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const double* c = table.phi.data() + p * n;
      double x = 0.0, y = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        x += c[i] * pose[i].x;
        y += c[i] * pose[i].y;
      }
      if (green) {
        const double* d = table.psi.data() + p * n;
        for (std::size_t j = 0; j < n; ++j) {
          x += d[j] * scaled_normals[j].x;
          y += d[j] * scaled_normals[j].y;
        }
      }
      out[p] = {x, y};
    }
  });
}

}  // namespace morphox
