// morphox benchmarks (Google Benchmark). Run on demand, never as tests:
//   build/tools/bench/morphox_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// Each benchmark family lives in its own file; this one only provides main(), with the same
// allocator policy as the morphox program so that frame times match what users get.

#include <benchmark/benchmark.h>

#include "core/memory_policy.h"

int main(int argc, char** argv) {
  morphox::keep_large_allocations_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
