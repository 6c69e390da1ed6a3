#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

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
