#include "morphox/verify.h"

#include <stdexcept>

#include "api/shot_impl.h"
#include "renderer/inspect/verify.h"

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

}  // namespace morphox
