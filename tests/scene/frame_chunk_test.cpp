// Chunks of a frame list: --chunk K/N and the Slurm array environment.

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <string>

#include "scene/frame_spec.h"

namespace morphox {
namespace {

std::vector<int> range(int first, int last) {
  std::vector<int> frames(last - first + 1);
  std::iota(frames.begin(), frames.end(), first);
  return frames;
}

TEST(FrameChunk, ParsesKOverN) {
  const FrameChunkResult r = parse_frame_chunk("3/8");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.chunk.index, 3);
  EXPECT_EQ(r.chunk.count, 8);
  EXPECT_TRUE(parse_frame_chunk("1/1").ok());
}

TEST(FrameChunk, RejectsInvalidChunksNamingTheText) {
  for (const char* bad : {"", "3", "0/4", "5/4", "-1/4", "1/0", "a/b", "1/2/3", "1 /", "2/4x"}) {
    const FrameChunkResult r = parse_frame_chunk(bad);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error.find("'" + std::string(bad) + "'"), std::string::npos) << r.error;
  }
}

TEST(FrameChunk, EvenSplitIsContiguous) {
  const std::vector<int> frames = range(1, 48);
  EXPECT_EQ(chunk_frames(frames, {1, 4}), range(1, 12));
  EXPECT_EQ(chunk_frames(frames, {2, 4}), range(13, 24));
  EXPECT_EQ(chunk_frames(frames, {4, 4}), range(37, 48));
}

TEST(FrameChunk, UnevenSplitPutsTheLongerChunksFirst) {
  const std::vector<int> frames = range(1001, 1010);  // 10 frames in 4 chunks: 3 3 2 2
  EXPECT_EQ(chunk_frames(frames, {1, 4}), range(1001, 1003));
  EXPECT_EQ(chunk_frames(frames, {2, 4}), range(1004, 1006));
  EXPECT_EQ(chunk_frames(frames, {3, 4}), range(1007, 1008));
  EXPECT_EQ(chunk_frames(frames, {4, 4}), range(1009, 1010));
}

TEST(FrameChunk, MoreChunksThanFramesLeavesTheLastOnesEmpty) {
  const std::vector<int> frames = {5, 7, 9};
  EXPECT_EQ(chunk_frames(frames, {1, 5}), std::vector<int>{5});
  EXPECT_EQ(chunk_frames(frames, {3, 5}), std::vector<int>{9});
  EXPECT_TRUE(chunk_frames(frames, {4, 5}).empty());
  EXPECT_TRUE(chunk_frames(frames, {5, 5}).empty());
  EXPECT_TRUE(chunk_frames({}, {1, 3}).empty());
}

// Property: for any size and chunk count, the chunks concatenate to the list, keep its order
// (also for stepped, reversed and listed specs), and differ in length by at most one.
TEST(FrameChunk, ChunksPartitionTheListInOrder) {
  for (const char* spec : {"1-48", "1001-1100x3", "10-1", "1-5,20,30-40x2", "-3-4"}) {
    const std::vector<int> frames = parse_frame_spec(spec).frames;
    for (int n = 1; n <= int(frames.size()) + 3; ++n) {
      std::vector<int> joined;
      std::size_t shortest = frames.size(), longest = 0;
      for (int k = 1; k <= n; ++k) {
        const std::vector<int> chunk = chunk_frames(frames, {k, n});
        joined.insert(joined.end(), chunk.begin(), chunk.end());
        shortest = std::min(shortest, chunk.size());
        longest = std::max(longest, chunk.size());
      }
      EXPECT_EQ(joined, frames) << spec << " in " << n;
      EXPECT_LE(longest - shortest, 1u) << spec << " in " << n;
    }
  }
}

using Env = std::map<std::string, std::string>;

FrameChunkResult from_env(const Env& env) {
  return frame_chunk_from_slurm([&](const char* name) -> const char* {
    auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(FrameChunk, SlurmTaskCountAndMin) {
  // sbatch --array=0-3: ids 0..3 are chunks 1..4.
  FrameChunkResult r = from_env({{"SLURM_ARRAY_TASK_ID", "2"},
                                 {"SLURM_ARRAY_TASK_COUNT", "4"},
                                 {"SLURM_ARRAY_TASK_MIN", "0"},
                                 {"SLURM_ARRAY_TASK_MAX", "3"}});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.chunk.index, 3);
  EXPECT_EQ(r.chunk.count, 4);
  // sbatch --array=1-4
  r = from_env({{"SLURM_ARRAY_TASK_ID", "1"},
                {"SLURM_ARRAY_TASK_COUNT", "4"},
                {"SLURM_ARRAY_TASK_MIN", "1"}});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.chunk.index, 1);
  EXPECT_EQ(r.chunk.count, 4);
}

TEST(FrameChunk, SlurmMinMaxAndStepWithoutCount) {
  // sbatch --array=10-40:10: ids 10 20 30 40 are chunks 1..4.
  const FrameChunkResult r = from_env({{"SLURM_ARRAY_TASK_ID", "30"},
                                       {"SLURM_ARRAY_TASK_MIN", "10"},
                                       {"SLURM_ARRAY_TASK_MAX", "40"},
                                       {"SLURM_ARRAY_TASK_STEP", "10"}});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.chunk.index, 3);
  EXPECT_EQ(r.chunk.count, 4);
}

TEST(FrameChunk, SlurmErrorsNameWhatIsMissing) {
  FrameChunkResult r = from_env({});
  EXPECT_NE(r.error.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << r.error;
  r = from_env({{"SLURM_ARRAY_TASK_ID", "3"}});
  EXPECT_NE(r.error.find("SLURM_ARRAY_TASK_COUNT"), std::string::npos) << r.error;
  // A sparse array (--array=1,5,9 has count 3, min 1) cannot map id 9 to chunk 9 of 3.
  r = from_env({{"SLURM_ARRAY_TASK_ID", "9"},
                {"SLURM_ARRAY_TASK_COUNT", "3"},
                {"SLURM_ARRAY_TASK_MIN", "1"}});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("sparse"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace morphox
