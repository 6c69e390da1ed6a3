#include "renderer/deform/deform_mesh.h"

#include <stdexcept>
#include <vector>

#include "renderer/coordinates/harmonic.h"

namespace morphox {

void deform_mesh_vertices(const CoordinateTable& table, const RestMesh& mesh,
                          std::span<const Vec2> rest, std::span<const Vec2> pose,
                          std::span<Vec2> out) {
  if (try_deform_points(table, rest, pose, out)) return;
  if (mesh.vertices.size() != table.point_count || out.size() != table.point_count ||
      pose.size() != rest.size()) {
    throw std::invalid_argument("deform_mesh_vertices: the table is not the mesh's");
  }
  if (table.method != CoordinateMethod::harmonic) {
    deform_points_directly(table, mesh.cage_location, rest, pose, out);
    return;
  }
  // The harmonic map of the pose is the harmonic extension of its two components: one
  // factorisation and two right-hand sides (of the displacement, so the rest comes back exact).
  const std::size_t n = rest.size();
  std::vector<double> moved(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    moved[2 * i] = pose[i].x - rest[i].x;
    moved[2 * i + 1] = pose[i].y - rest[i].y;
  }
  const std::vector<double> displacement = HarmonicSolver(mesh, n).solve(moved, 2);
  for (std::size_t p = 0; p < out.size(); ++p) {
    out[p] = mesh.vertices[p] + Vec2{displacement[2 * p], displacement[2 * p + 1]};
  }
}

CoordinateTable coordinate_form(const CoordinateTable& table, const RestMesh& mesh,
                                std::span<const Vec2> rest) {
  if (!table.basis) return table;
  switch (table.method) {
    case CoordinateMethod::harmonic: {
      CoordinateTable coordinates;
      coordinates.method = table.method;
      coordinates.point_count = table.point_count;
      coordinates.cage_size = table.cage_size;
      coordinates.points = table.points;
      coordinates.phi = harmonic_coordinates_float(mesh, rest.size());
      return coordinates;
    }
    case CoordinateMethod::green:
      return build_green_point_coordinates(rest, table.points, mesh.cage_location,
                                           table.green_branches);
    case CoordinateMethod::mean_value:
      break;
  }
  return build_point_coordinates(table.method, rest, table.points);
}

}  // namespace morphox
