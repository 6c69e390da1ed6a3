#include "renderer/render/frame_renderer.h"

#include "renderer/render/motion_blur.h"

namespace morphox {

Image render_frame(const PreparedScene& prepared, double frame) {
  return render_motion_blurred(prepared, frame);
}

}  // namespace morphox
