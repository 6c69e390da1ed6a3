#include "renderer/render/render_pose.h"

#include <stdexcept>

#include "renderer/render/render_internal.h"

namespace morphox {

Image render_pose(const PreparedScene& prepared, const Pose& pose, Vec2 shift,
                  const std::atomic<bool>* cancel) {
  if (pose.size() != prepared.settings.rest_cage.size()) {
    throw std::invalid_argument("render_pose: the pose must have one vertex per cage vertex");
  }
  if (prepared.settings.mapping != Mapping::forward) {
    if (shift.x == 0.0 && shift.y == 0.0) {
      return render_detail::render_inverse(prepared, pose, cancel);
    }
    Pose placed = pose;
    for (Vec2& v : placed) v += shift;
    return render_detail::render_inverse(prepared, placed, cancel);
  }
  DeformedMesh deformed = deformed_mesh(prepared, pose, shift, cancel);
  return render_detail::draw_mesh(prepared, deformed, prepared.mesh.vertices);
}

}  // namespace morphox
