// libFuzzer target: `--set KEY=VALUE` overrides (scene_overrides.h) applied to a valid scene
// through load_scene_string. Each input line is one override; at most 16 are applied.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_io.h"

namespace {

// A scene touching most sections, so that overrides have maps and sequences to walk into.
constexpr const char* kScene = R"(morphox: 1
image: figure.png
cage: [[60, 40], [160, 40], [160, 100], [160, 140], [160, 220], [60, 220]]
coordinates:
  method: green
  exterior: clear
  green:
    open_edges: [2]
sampling: {filter: bilinear}
timeline:
  fps: 24
  frames: 1-24
  interpolation: linear
  keys:
    - frame: 1
      pose: rest
      ease: ease-in-out
    - frame: 12
      pose: [[60, 40], [160, 40], [166, 86], [172, 124], [160, 220], [60, 220]]
    - frame: 18
      pose: {from: rest, translate: [4, 2]}
    - frame: 24
      pose: previous
output:
  path: out/figure.####.png
  depth: 16
  motion_blur: {shutter: 0.5, samples: 4}
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> overrides;
  for (std::string line; overrides.size() < 16 && std::getline(in, line);) {
    overrides.push_back(line);
  }
  (void)morphox::load_scene_string(kScene, overrides, "<fuzz>", ".");
  return 0;
}
