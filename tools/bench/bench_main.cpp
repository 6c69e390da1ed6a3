// morphox benchmarks (Google Benchmark). Run on demand, never as tests:
//   build/tools/bench/morphox_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Each benchmark family lives in its own file; this one only provides main().

#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
