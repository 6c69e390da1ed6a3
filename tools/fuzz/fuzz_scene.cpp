// libFuzzer target: scene text through load_scene_string (YAML reading, decoding, defaults
// and validate_scene). Bad input must come back as diagnostics, never as a crash or a throw.

#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const morphox::SceneLoadResult result = morphox::load_scene_string(text, "<fuzz>", ".");
  // load_scene_string validated the scene; validating the decoded scene again, as code that
  // builds scenes does, must agree.
  if (result.ok() && !morphox::validate_scene(result.scene).empty()) __builtin_trap();
  return 0;
}
