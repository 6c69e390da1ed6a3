#pragma once
// Scene text and diagnostics shared by the loader tests.

#include <string>

#include "scene/scene_io.h"

namespace morphox::testing {

/// The three lines every loader test scene starts with (a 100 px square cage).
inline const std::string square_scene_head =
    "morphox: 1\n"
    "image: star.png\n"
    "cage: [[0, 0], [100, 0], [100, 100], [0, 100]]\n";

/// Every diagnostic of `r`, one formatted per line, for failure messages.
inline std::string all_errors(const SceneLoadResult& r) {
  std::string out;
  for (const Diagnostic& d : r.errors) out += format_diagnostic(d) + "\n";
  return out;
}

}  // namespace morphox::testing
