#include "renderer/render/motion_blur.h"

#include "renderer/render/render_pose.h"

namespace morphox {

std::vector<double> motion_blur_sample_times(const MotionBlurSettings& blur, double frame) {
  if (!blur.enabled()) return {frame};
  std::vector<double> times(std::size_t(blur.samples));
  for (int i = 0; i < blur.samples; ++i) {
    times[std::size_t(i)] = frame + blur.shutter * ((i + 0.5) / blur.samples - 0.5);
  }
  return times;
}

Image render_motion_blurred(const PreparedScene& prepared, double frame) {
  const std::vector<double> times = motion_blur_sample_times(prepared.settings.motion_blur, frame);
  if (times.size() == 1) return render_pose(prepared, prepared.timeline.pose_at(frame));
  Image sum;
  for (double t : times) {
    Image image = render_pose(prepared, prepared.timeline.pose_at(t));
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
