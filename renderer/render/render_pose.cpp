#include "renderer/render/render_pose.h"

#include <stdexcept>

#include "renderer/render/render_internal.h"

namespace morphox {

Image render_pose(const PreparedScene& prepared, const Pose& pose) {
  if (pose.size() != prepared.settings.rest_cage.size()) {
    throw std::invalid_argument("render_pose: the pose must have one vertex per cage vertex");
  }
  return prepared.settings.mapping == Mapping::forward
             ? render_detail::render_forward(prepared, pose)
             : render_detail::render_inverse(prepared, pose);
}

}  // namespace morphox
