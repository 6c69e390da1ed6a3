#include "renderer/render/render_internal.h"
#include "renderer/render/render_pose.h"

namespace morphox {

namespace render_detail {

Image render_forward(const PreparedScene& prepared, const Pose& pose) {
  return draw_mesh(prepared, prepared.mesh, prepared.settings.exterior == Exterior::deform,
                   deformed_canvas_vertices(prepared, pose), prepared.mesh.vertices,
                   prepared.boundary_edges, prepared.drawn_triangles);
}

}  // namespace render_detail
}  // namespace morphox
