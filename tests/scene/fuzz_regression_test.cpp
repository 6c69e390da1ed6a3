// Inputs found by the fuzzers of tools/fuzz (run.sh); each failed under ASan before its fix.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scene/frame_spec.h"
#include "scene/scene_io.h"
#include "tests/scene/scene_text.h"

namespace morphox {
namespace {

using testing::all_errors;

// yaml_reader.cpp kept a reference to `it->first` of a yaml-cpp map iterator, a member of a
// temporary proxy: every mapping key was read after its lifetime (stack-use-after-scope on
// examples/01_star_to_circle/scene.yaml, the first seed).
TEST(FuzzRegression, MapKeysOutliveTheIterator) {
  const SceneLoadResult example =
      load_scene_file(MORPHOX_SOURCE_DIR "/examples/01_star_to_circle/scene.yaml");
  EXPECT_TRUE(example.ok()) << all_errors(example);

  // The key's location, scalar and duplicate check all read that key node.
  const SceneLoadResult r = load_scene_string(testing::square_scene_head +
                                                  "canvas: {size: [8, 8]}\n"
                                                  "sampling: {filter: nearest, filter: ewa}\n"
                                                  "? [a, b]\n"
                                                  ": 1\n",
                                              "s.yaml", ".");
  ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
  EXPECT_EQ(format_diagnostic(r.errors[0]),
            "s.yaml:5:29: error: duplicate key 'filter' in sampling (first given at line 5)");
  EXPECT_EQ(r.errors[1].location.line, 6) << all_errors(r);
  EXPECT_NE(r.errors[1].message.find("keys must be plain words"), std::string::npos)
      << all_errors(r);
}

// printf_placeholder accumulated the width of `%0Nd` in an int before refusing N > 32, so a
// long run of digits overflowed (UBSan: signed integer overflow in frame_spec.cpp).
TEST(FuzzRegression, HugePrintfWidthIsNoPlaceholder) {
  const std::string pattern = "f%0400000000000000000d.png";
  EXPECT_FALSE(has_frame_placeholder(pattern));
  EXPECT_EQ(expand_frame_pattern(pattern, 7), pattern);
  EXPECT_EQ(expand_frame_pattern("f%033d.png", 7), "f%033d.png");
  EXPECT_EQ(expand_frame_pattern("f%032d.png", 7), "f" + std::string(31, '0') + "7.png");
}

// fuzz_frame_spec: `1-1000000` and `5-214748,-2147483648,5` took over a second in the
// instrumented build while a hash set (then a sort) removed repeats; the list at the cap must come
// back whole, in order, and repeats must still keep their first position.
TEST(FuzzRegression, MillionFrameListKeepsOrderWithoutRepeats) {
  FrameSpecResult million = parse_frame_spec("1-1000000");
  ASSERT_TRUE(million.ok()) << million.error;
  ASSERT_EQ(million.frames.size(), 1'000'000u);
  EXPECT_EQ(million.frames.front(), 1);
  EXPECT_EQ(million.frames.back(), 1'000'000);
  EXPECT_TRUE(std::is_sorted(million.frames.begin(), million.frames.end()));

  FrameSpecResult repeats = parse_frame_spec("5,1-3,9-1x4,2,5");
  ASSERT_TRUE(repeats.ok()) << repeats.error;
  EXPECT_EQ(repeats.frames, (std::vector<int>{5, 1, 2, 3, 9}));

  // A span far wider than the list takes the hashed path.
  FrameSpecResult sparse = parse_frame_spec("2000000000,1-3,2000000000,-2000000000,2,1-1000x999");
  ASSERT_TRUE(sparse.ok()) << sparse.error;
  EXPECT_EQ(sparse.frames, (std::vector<int>{2000000000, 1, 2, 3, -2000000000, 1000}));
}

}  // namespace
}  // namespace morphox
