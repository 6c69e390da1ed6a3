#include "renderer/deform/build_coordinates.h"

#include <stdexcept>

#include "renderer/coordinates/harmonic.h"

namespace morphox {

CoordinateTable build_coordinates(std::span<const Vec2> rest_cage, const RestMesh& mesh,
                                  const CoordinateOptions& options,
                                  std::span<const int> vertex_branches) {
  auto step = [&](std::string_view name) {
    if (options.on_step) options.on_step(name);
  };
  const std::atomic<bool>* const cancel = options.cancel;
  switch (options.method) {
    case CoordinateMethod::harmonic: {
      // The FEM mesh is the render mesh: the solve gives every mesh vertex's coordinates.
      CoordinateTable table;
      table.method = CoordinateMethod::harmonic;
      table.point_count = mesh.vertices.size();
      table.cage_size = rest_cage.size();
      table.points = mesh.vertices;
      const HarmonicSolver solver(mesh, rest_cage.size(), cancel, options.on_step);
      step("harmonic solve");
      if (!options.basis) {
        table.phi = harmonic_coordinates_float(solver);
        return table;
      }
      // Boundary data: column 2j (2j + 1) is the x (y) of direction j at every cage vertex.
      const PoseBasis& basis = *options.basis;
      const std::size_t n = rest_cage.size(), columns = 2 * basis.dimension();
      std::vector<double> values(n * columns);
      for (std::size_t j = 0; j < basis.dimension(); ++j) {
        const std::span<const double> q = basis.direction(j);
        for (std::size_t i = 0; i < n; ++i) {
          values[i * columns + 2 * j] = q[2 * i];
          values[i * columns + 2 * j + 1] = q[2 * i + 1];
        }
      }
      table.basis = basis;
      if (columns > 0) table.basis_maps = solver.solve_float(values, columns);
      return table;
    }
    case CoordinateMethod::green: {
      if (vertex_branches.size() != mesh.vertices.size()) {
        throw std::invalid_argument(
            "build_coordinates: green needs one branch per mesh vertex (split_green_branches)");
      }
      step("coordinates");
      if (options.basis) {
        return build_basis_point_maps(CoordinateMethod::green, *options.basis, rest_cage,
                                      mesh.vertices, mesh.cage_location, vertex_branches, cancel);
      }
      return build_green_point_coordinates(rest_cage, mesh.vertices, mesh.cage_location,
                                           vertex_branches, cancel);
    }
    case CoordinateMethod::mean_value:
      break;
  }
  step("coordinates");
  if (options.basis) {
    return build_basis_point_maps(options.method, *options.basis, rest_cage, mesh.vertices, {}, {},
                                  cancel);
  }
  return build_point_coordinates(options.method, rest_cage, mesh.vertices, cancel);
}

}  // namespace morphox
