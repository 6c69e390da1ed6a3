#include "renderer/render/motion_blur.h"

namespace morphox {

std::vector<double> motion_blur_sample_times(const MotionBlurSettings& blur, double frame) {
  if (!blur.enabled()) return {frame};
  std::vector<double> times(std::size_t(blur.samples));
  for (int i = 0; i < blur.samples; ++i) {
    times[std::size_t(i)] = frame + blur.shutter * ((i + 0.5) / blur.samples - 0.5);
  }
  return times;
}

}  // namespace morphox
