#!/usr/bin/env bash
# The CTest entry `sanitized_suite` (registered when build/ is configured with
# MORPHOX_SANITIZED_BUILD, as tools/setup.sh does under CI): brings the AddressSanitizer +
# UndefinedBehaviorSanitizer build up to date and runs its GoogleTest suite, whose CLI tests
# run that build's morphox, so parsing, preparing, rendering and writing frames all run
# instrumented. Every sanitizer report is fatal (cmake/sanitize.cmake), failing the entry.
#   sanitized_suite.sh BUILD_DIR GTEST_FILTER
set -euo pipefail
build=$1
filter=$2
cmake --build "$build" --target morphox_tests
# halt_on_error: the first report ends the process with a non-zero exit; the CLI tests see
# a sanitized morphox's failure as a failed expectation.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
exec "$build/tests/morphox_tests" --gtest_brief=1 --gtest_filter="$filter"
