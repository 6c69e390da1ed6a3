// Frame lists, chunks and patterns (include/morphox/frames.h): the parsers' errors are thrown,
// naming the text, and chunks partition a list.
#include "morphox/frames.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace morphox {
namespace {

// The message of the std::invalid_argument `parse` throws, or "" when it throws none.
template <typename Parse>
std::string invalid_argument_of(Parse&& parse) {
  try {
    parse();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ApiFrames, ListsRangesStepsRepeatsAndErrors) {
  EXPECT_EQ(parse_frames("1-5x2,10,3,-2--4"), (std::vector<int>{1, 3, 5, 10, -2, -3, -4}));
  EXPECT_EQ(invalid_argument_of([] { parse_frames("1-x"); }),
            "invalid frame range '1-x' (expected N, A-B or A-BxS with S > 0)");
  EXPECT_EQ(invalid_argument_of([] { parse_frames(" "); }), "empty frame list");
  EXPECT_EQ(invalid_argument_of([] { parse_frames("1-2000000"); }),
            "frame range '1-2000000' makes more than 1000000 frames");
}

TEST(ApiFrames, ChunksPartitionAList) {
  EXPECT_EQ(parse_chunk("2/3").index, 2);
  EXPECT_EQ(parse_chunk("2/3").count, 3);
  EXPECT_EQ(invalid_argument_of([] { parse_chunk("4/3"); }),
            "invalid chunk '4/3' (need 1 <= K <= N)");
  const std::vector<int> frames = parse_frames("1-10");
  std::vector<int> joined;
  for (int k = 1; k <= 4; ++k) {
    const std::vector<int> part = chunk_frames(frames, {k, 4});
    EXPECT_EQ(part.size(), k <= 2 ? 3u : 2u) << k;
    joined.insert(joined.end(), part.begin(), part.end());
  }
  EXPECT_EQ(joined, frames);
}

TEST(ApiFrames, TheSlurmChunkComesFromTheEnvironment) {
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(invalid_argument_of([] { slurm_array_chunk(); }),
            "SLURM_ARRAY_TASK_ID is not set (not running as a Slurm array task?)");
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  const FrameChunk chunk = slurm_array_chunk();
  EXPECT_EQ(chunk.index, 4);
  EXPECT_EQ(chunk.count, 4);
  for (const char* name :
       {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT"}) {
    ::unsetenv(name);
  }
}

TEST(ApiFrames, PatternsPadTheFrameNumber) {
  EXPECT_EQ(frame_path("out/f.####.png", 12), "out/f.0012.png");
  EXPECT_EQ(frame_path("f.%03d.exr", -5), "f.-005.exr");
  EXPECT_EQ(frame_path("100%%.#.png", 7), "100%.7.png");
  EXPECT_TRUE(has_frame_placeholder("f.#.png"));
  EXPECT_TRUE(has_frame_placeholder("f.%04d.png"));
  EXPECT_FALSE(has_frame_placeholder("f.png"));
  EXPECT_FALSE(has_frame_placeholder("100%%.png"));
}

}  // namespace
}  // namespace morphox
