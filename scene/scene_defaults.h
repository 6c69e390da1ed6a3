#pragma once
/// Defaults that depend on other fields, in one place: the loader fills scenes from files with
/// them, and scenes built in code (tests, benchmarks) call the same functions.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/scene.h"

namespace morphox {

/// The exterior a method gets unless the scene names one: mean value coordinates are defined
/// everywhere (deform), harmonic and green ones only inside the cage (clear).
Exterior default_exterior(CoordinateMethod method);

/// The frames rendered without `timeline.frames`: every frame from the first key to the last
/// (at most 1,000,000 of them), frame 1 when there are no keys.
std::vector<int> default_frames(const std::vector<Key>& keys);

/// The same for a scene with layers: every frame from the first to the last frame keyed
/// anywhere in the shot (the layers' pose, offset, opacity and visible keys, the order's keys);
/// frame 1 when nothing is keyed. The skeleton's keys count too. For a scene without layers
/// or skeleton keys, default_frames(timeline.keys).
std::vector<int> scene_default_frames(const Scene& scene);

}  // namespace morphox
