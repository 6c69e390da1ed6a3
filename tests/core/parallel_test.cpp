#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

#include "core/cancel.h"

namespace morphox {
namespace {

// Every index of the range is visited exactly once, in blocks that tile it.
TEST(Parallel, ForAndForBlocksVisitEveryIndexOnce) {
  std::vector<std::atomic<int>> visits(10007);
  parallel_for(0, visits.size(), [&](std::size_t i) { ++visits[i]; });
  parallel_for_blocks(0, visits.size(), 512, [&](std::size_t begin, std::size_t end) {
    ASSERT_LT(begin, end);
    for (std::size_t i = begin; i < end; ++i) ++visits[i];
  });
  for (const auto& v : visits) ASSERT_EQ(v.load(), 2);
}

// A flag set while the loop runs stops it: the bodies not yet started never run and Cancelled
// reaches the caller (blocks and single indices alike).
TEST(Parallel, ASetCancelFlagStopsTheLoopWithCancelled) {
  for (const bool blocks : {false, true}) {
    std::atomic<bool> cancel{false};
    std::atomic<int> ran{0};
    auto body = [&] {
      if (++ran == 10) cancel = true;
    };
    if (blocks) {
      EXPECT_THROW(parallel_for_blocks(
                       0, 100000, 1, [&](std::size_t, std::size_t) { body(); }, &cancel),
                   Cancelled);
    } else {
      EXPECT_THROW(parallel_for(
                       0, 100000, [&](std::size_t) { body(); }, &cancel),
                   Cancelled);
    }
    // At most the bodies already running when the flag was set (one per thread) run after it.
    EXPECT_LT(ran.load(), 10 + 2 * current_concurrency() + 2) << blocks;
  }
  std::atomic<bool> unset{false};
  std::atomic<int> ran{0};
  parallel_for(
      0, 1000, [&](std::size_t) { ++ran; }, &unset);
  EXPECT_EQ(ran.load(), 1000);
}

// Joining the workers (as main does before exiting) leaves the scheduler usable: later
// parallel work starts it again.
TEST(Parallel, WorkAfterJoiningTheWorkersStillRuns) {
  std::atomic<int> total{0};
  {
    const WorkerThreadsJoin join;
    parallel_for(0, 1000, [&](std::size_t) { ++total; });
  }
  parallel_for(0, 1000, [&](std::size_t) { ++total; });
  EXPECT_EQ(total.load(), 2000);
}

}  // namespace
}  // namespace morphox
