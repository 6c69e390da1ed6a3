#include <vector>

#include "renderer/deform/deform_mesh.h"

#include "renderer/render/render_internal.h"
#include "renderer/render/render_pose.h"

namespace morphox {

std::vector<Vec2> deformed_canvas_vertices(const PreparedScene& prepared, const Pose& pose) {
  std::vector<Vec2> vertices(prepared.mesh.vertices.size());
  deform_mesh_vertices(prepared.table, prepared.mesh, prepared.settings.rest_cage, pose, vertices);
  for (Vec2& v : vertices) v += prepared.settings.canvas_offset;
  return vertices;
}

namespace render_detail {

Image render_forward(const PreparedScene& prepared, const Pose& pose) {
  return draw_mesh(prepared, prepared.mesh, prepared.settings.exterior == Exterior::deform,
                   deformed_canvas_vertices(prepared, pose), prepared.mesh.vertices,
                   prepared.boundary_edges, prepared.drawn_triangles);
}

}  // namespace render_detail
}  // namespace morphox
