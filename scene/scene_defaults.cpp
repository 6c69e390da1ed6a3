#include "scene/scene_defaults.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene/enum_names.h"

namespace morphox {

Exterior default_exterior(CoordinateMethod method) {
  return method == CoordinateMethod::mean_value ? Exterior::deform : Exterior::clear;
}

std::vector<int> default_frames(const std::vector<Key>& keys) {
  const int first = keys.empty() ? 1 : keys.front().frame;
  const int last = keys.empty() ? 1 : keys.back().frame;
  std::vector<int> frames;
  for (int frame = first; frame <= last && frames.size() < 1'000'000; ++frame) {
    frames.push_back(frame);
  }
  if (frames.empty()) frames.push_back(first);
  return frames;
}

}  // namespace morphox
