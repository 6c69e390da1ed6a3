#include "renderer/render/frame_renderer.h"

#include <vector>

#include "core/cancel.h"
#include "renderer/render/motion_blur.h"

namespace morphox {

Image render_frame(const PreparedScene& prepared, double frame, const std::atomic<bool>* cancel) {
  const std::vector<double> times = motion_blur_sample_times(prepared.settings.motion_blur, frame);
  if (times.size() == 1) return render_pose(prepared, prepared.timeline.pose_at(frame), {}, cancel);
  Image sum;
  for (double t : times) {
    throw_if_cancelled(cancel);
    Image image = render_pose(prepared, prepared.timeline.pose_at(t), {}, cancel);
    if (sum.pixels().empty()) {
      sum = std::move(image);
      continue;
    }
    for (std::size_t i = 0; i < sum.pixels().size(); ++i) sum.pixels()[i] += image.pixels()[i];
  }
  const float scale = 1.0f / float(times.size());
  for (float& v : sum.pixels()) v *= scale;
  return sum;
}

}  // namespace morphox
