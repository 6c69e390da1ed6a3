#pragma once
// Scene text and diagnostics shared by the loader tests.

#include <gtest/gtest.h>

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

/// `text` loaded as the file s.yaml in the folder /shots/a.
inline SceneLoadResult load_test_scene(const std::string& text) {
  return load_scene_string(text, "s.yaml", "/shots/a");
}

/// Expects exactly one error in load_test_scene(text), at line:column of s.yaml, whose message
/// contains `fragment`.
inline void expect_one_error(const std::string& text, int line, int column,
                             const std::string& fragment) {
  SceneLoadResult r = load_test_scene(text);
  ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
  EXPECT_EQ(r.errors[0].location.line, line) << all_errors(r);
  EXPECT_EQ(r.errors[0].location.column, column) << all_errors(r);
  EXPECT_NE(r.errors[0].message.find(fragment), std::string::npos) << all_errors(r);
  EXPECT_EQ(r.errors[0].file, "s.yaml");
}

}  // namespace morphox::testing
