#include "renderer/deform/build_coordinates.h"

#include "renderer/coordinates/harmonic.h"
#include "renderer/deform/green_map.h"

namespace morphox {

CoordinateOptions coordinate_options(const CoordinateSettings& settings) {
  CoordinateOptions options;
  options.method = settings.method;
  options.green_open_edges = settings.green.open_edges;
  return options;
}

CoordinateTable build_coordinates(std::span<const Vec2> rest_cage, RestMesh& mesh,
                                  const CoordinateOptions& options) {
  switch (options.method) {
    case CoordinateMethod::harmonic: {
      // The FEM mesh is the render mesh: the solve gives every mesh vertex's coordinates.
      CoordinateTable table;
      table.method = CoordinateMethod::harmonic;
      table.point_count = mesh.vertices.size();
      table.cage_size = rest_cage.size();
      table.points = mesh.vertices;
      table.phi = harmonic_coordinates_float(mesh, rest_cage.size());
      return table;
    }
    case CoordinateMethod::green: {
      // Branches of the partial-cage map get their own vertices where their values differ.
      const std::vector<int> branches =
          split_green_branches(mesh, rest_cage, options.green_open_edges);
      return build_green_point_coordinates(rest_cage, mesh.vertices, mesh.cage_location, branches);
    }
    case CoordinateMethod::mean_value:
      break;
  }
  return build_point_coordinates(options.method, rest_cage, mesh.vertices);
}

}  // namespace morphox
