#include "renderer/render/deformed_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "renderer/deform/deform_mesh.h"

namespace morphox {

DeformedMesh place_mesh(const RestMesh& mesh, std::vector<Vec2> canvas_vertices, int width,
                        int height, bool draw_exterior, const std::vector<bool>& drawn,
                        std::span<const MeshBoundaryEdge> boundary) {
  DeformedMesh out;
  out.mesh = &mesh;
  out.width = width;
  out.height = height;
  out.canvas_vertices = std::move(canvas_vertices);
  out.snapped =
      snap_drawn_triangles(mesh, draw_exterior, out.canvas_vertices, width, height, drawn);
  out.bands = bin_triangles_by_band(out.snapped, height, kBandRows);
  out.boundary = boundary_segments(mesh.triangles, boundary, out.canvas_vertices);
  return out;
}

void claim_owners(DeformedMesh& deformed) {
  if (deformed.claimed()) return;
  deformed.start_claiming();
  for_each_band(
      deformed.height,
      [&](std::size_t band, BandRows rows) {
        const std::span<std::int32_t> owners(deformed.unclaim_rows(rows),
                                             std::size_t(rows.row1 - rows.row0) * deformed.width);
        for (std::uint32_t i : deformed.bands.band(band)) {
          rasterize_triangle(deformed.snapped[i], deformed.width, rows.row0, rows.row1, owners);
        }
      },
      deformed.cancel);
}

std::vector<Vec2> deformed_canvas_vertices(const PreparedScene& prepared, const Pose& pose,
                                           Vec2 shift) {
  std::vector<Vec2> vertices(prepared.mesh.vertices.size());
  deform_mesh_vertices(prepared.table, prepared.mesh, prepared.settings.rest_cage, pose, vertices);
  for (Vec2& v : vertices) v += prepared.settings.canvas_offset;
  // Only when placed: a single-image scene's vertices stay bit for bit what they were.
  if (shift.x != 0.0 || shift.y != 0.0) {
    for (Vec2& v : vertices) v += shift;
  }
  return vertices;
}

DeformedMesh deformed_mesh(const PreparedScene& prepared, const Pose& pose, Vec2 shift,
                           const std::atomic<bool>* cancel) {
  const RenderSettings& settings = prepared.settings;
  if (settings.mapping != Mapping::forward) {
    throw std::invalid_argument("deformed_mesh: needs coordinates.mapping: forward");
  }
  DeformedMesh placed = place_mesh(prepared.mesh, deformed_canvas_vertices(prepared, pose, shift),
                                   settings.canvas_width, settings.canvas_height,
                                   settings.exterior == Exterior::deform, prepared.drawn_triangles,
                                   prepared.boundary_edges);
  placed.cancel = cancel;
  return placed;
}

}  // namespace morphox
