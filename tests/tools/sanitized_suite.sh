#!/usr/bin/env bash
# The CTest entry `sanitized_suite` (registered when build/ is configured with
# MORPHOX_SANITIZED_BUILD, as tools/setup.sh does under CI): brings the AddressSanitizer +
# UndefinedBehaviorSanitizer build up to date and runs its GoogleTest suite, whose CLI tests
# run that build's morphox, so parsing, preparing, rendering and writing frames all run
# instrumented. Every sanitizer report is fatal (cmake/sanitize.cmake), failing the entry.
#   sanitized_suite.sh BUILD_DIR GTEST_FILTER
# The suite is split into one GoogleTest shard per core (MORPHOX_SANITIZED_SHARDS overrides),
# run at once: the entry fails if any shard fails, and shows each failing shard's output.
set -euo pipefail
build=$1
filter=$2
shards=${MORPHOX_SANITIZED_SHARDS:-$(nproc)}
cmake --build "$build" --target morphox_tests
# halt_on_error: the first report ends the process with a non-zero exit; the CLI tests see
# a sanitized morphox's failure as a failed expectation.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
pids=()
for ((i = 0; i < shards; ++i)); do
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i \
    "$build/tests/morphox_tests" --gtest_brief=1 --gtest_filter="$filter" >"$logs/$i" 2>&1 &
  pids+=($!)
done
failed=0
for ((i = 0; i < shards; ++i)); do
  if wait "${pids[$i]}"; then
    echo "sanitized_suite: shard $((i + 1)) of $shards: $(grep -E '^\[=+\] .* ran\.' "$logs/$i")"
  else
    failed=1
    echo "sanitized_suite: shard $((i + 1)) of $shards FAILED; its output:"
    cat "$logs/$i"
  fi
done
exit "$failed"
