#pragma once
/// Pose operations (translate, rotate, scale, move, circle, regular) on cage vertices.

#include <vector>

#include "morphox/scene.h"

namespace morphox {

/// Applies one operation in place to `vertices` (one per cage vertex, user order). The operation
/// acts on every vertex, or on the members of `scene.groups[op.group]` when it names a group.
/// `move` offsets only the listed vertices (with a group: only those that are members).
/// Pivots left unset default to the centroid (vertex average) of the affected vertices.
/// Conventions (pixel space, y down):
/// - rotate: positive degrees turn counter-clockwise as seen on screen, so (1, 0) rotated by
///   90° about the origin becomes (0, −1).
/// - circle: each vertex moves to `center + radius · (v − center)/|v − center|`; a vertex exactly
///   at the centre goes to `center + (radius, 0)`.
/// - regular: vertex k of the m affected ones goes to angle `rotation + k·360°/m` (degrees,
///   counter-clockwise on screen from +x) on the circle, turning the same way round as the
///   affected vertices already do, so the polygon's orientation is kept.
void apply_pose_operation(const Scene& scene, const PoseOperation& op, std::vector<Vec2>& vertices);

}  // namespace morphox
