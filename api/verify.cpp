#include "morphox/verify.h"

#include <stdexcept>

#include "api/shot_impl.h"
#include "renderer/inspect/verify.h"
#include "renderer/render/shot_frame.h"

namespace morphox {

FrameVerification verify(const Shot& shot, int frame) {
  if (shot.impl().layered) {
    throw std::invalid_argument("verify: a shot of layers is verified layer by layer");
  }
  if (shot.scene().coordinates.mapping != Mapping::forward) {
    throw std::logic_error("verify: mapping: inverse has no st pass to check");
  }
  return shot.impl().run([&] { return verify_frame(shot.impl().prepared, double(frame)); });
}

FrameVerification verify(const Shot& shot, int frame, const std::string& layer) {
  const std::size_t index = layer_index(shot.impl(), layer);
  const PreparedShot& layered = *shot.impl().layered;
  const PreparedScene& prepared = layered.layers[index].prepared;
  if (prepared.settings.mapping != Mapping::forward) {
    throw std::logic_error("verify: layer '" + layer +
                           "' has mapping: inverse, no st pass to check");
  }
  return shot.impl().run([&] {
    const LayerPlacement placed = place_layers(layered, double(frame))[index];
    return verify_pose(prepared, placed.pose, placed.shift);
  });
}

}  // namespace morphox
