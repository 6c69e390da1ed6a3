#include "renderer/deform/coordinate_table.h"

#include <stdexcept>
#include <string>

#include "renderer/coordinates/mean_value.h"
#include "renderer/render/parallel.h"

namespace morphox {

CoordinateTable build_point_coordinates(CoordinateMethod method, std::span<const Vec2> cage,
                                        std::span<const Vec2> points) {
  if (method != CoordinateMethod::mean_value) {
    throw std::invalid_argument("build_point_coordinates: only mean-value is evaluated per point");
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
  parallel_for_blocks(0, table.point_count, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const double* c = table.phi.data() + p * n;
      double x = 0.0, y = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        x += c[i] * pose[i].x;
        y += c[i] * pose[i].y;
      }
      out[p] = {x, y};
    }
  });
}

}  // namespace morphox
