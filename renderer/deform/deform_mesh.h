#pragma once
/// Deforming a render's mesh for any pose, whichever form its table has.

#include <span>

#include "renderer/deform/coordinate_table.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

/// The deformed vertices of `mesh` (the mesh `table` was built for) for `pose`: deform_points
/// when the table renders the pose (try_deform_points), else — a pose-basis table and a pose
/// outside its span, e.g. a pose no key of the timeline spans — the map evaluated directly:
/// mean value and Green coordinates on the fly (deform_points_directly, the coordinate table's
/// bits), harmonic by a solve of the pose's two boundary components on the mesh.
void deform_mesh_vertices(const CoordinateTable& table, const RestMesh& mesh,
                          std::span<const Vec2> rest, std::span<const Vec2> pose,
                          std::span<Vec2> out);

/// The coordinate form of `table` (built for `mesh` against `rest`): a copy when it is one, else
/// the coordinate table build_coordinates gives without a basis (the same vertices and, for
/// Green, the branches the table records). For inspecting coordinates; it costs the full table.
CoordinateTable coordinate_form(const CoordinateTable& table, const RestMesh& mesh,
                                std::span<const Vec2> rest);

}  // namespace morphox
