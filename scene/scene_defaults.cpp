#include "scene/scene_defaults.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <utility>

#include "scene/enum_names.h"

namespace morphox {

Exterior default_exterior(CoordinateMethod method) {
  return method == CoordinateMethod::mean_value ? Exterior::deform : Exterior::clear;
}

namespace {

std::vector<int> frame_range(int first, int last) {
  std::vector<int> frames;
  for (int frame = first; frame <= last && frames.size() < 1'000'000; ++frame) {
    frames.push_back(frame);
  }
  if (frames.empty()) frames.push_back(first);
  return frames;
}

}  // namespace

std::vector<int> default_frames(const std::vector<Key>& keys) {
  if (keys.empty()) return frame_range(1, 1);
  return frame_range(keys.front().frame, keys.back().frame);
}

std::vector<int> scene_default_frames(const Scene& scene) {
  const bool rig_keys = scene.skeleton && !scene.skeleton->keys.empty();
  if (scene.layers.empty() && !rig_keys) return default_frames(scene.timeline.keys);
  std::optional<std::pair<int, int>> range;
  auto add = [&](int frame) {
    range = range ? std::pair(std::min(range->first, frame), std::max(range->second, frame))
                  : std::pair(frame, frame);
  };
  // The skeleton's keys count as any key of the scene.
  if (rig_keys) {
    for (const SkeletonKey& key : scene.skeleton->keys) add(key.frame);
  }
  for (const Key& key : scene.timeline.keys) add(key.frame);
  for (const Layer& layer : scene.layers) {
    for (const Key& key : layer.keys) add(key.frame);
    for (const auto& key : layer.offset.keys) add(key.frame);
    for (const auto& key : layer.opacity.keys) add(key.frame);
    for (const auto& key : layer.visible.keys) add(key.frame);
  }
  for (const OrderKey& key : scene.order) add(key.frame);
  return range ? frame_range(range->first, range->second) : frame_range(1, 1);
}

}  // namespace morphox
