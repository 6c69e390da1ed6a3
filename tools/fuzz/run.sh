#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) in build-fuzz/ and runs each for
# SECONDS (default 60). Exits 0 iff no target found a crash, sanitizer report, timeout (an
# input taking > 1 s) or out-of-memory (> 2 GB); otherwise names the target and reproducer.
#   tools/fuzz/run.sh [SECONDS] [TARGET...]
# TARGET (default: all, one after the other):
#   scene             scene text (load and validate)        seeds: corpus/, the examples
#   overrides         --set KEY=VALUE on a valid scene      seeds: corpus/, the tests' overrides
#   frame_spec        frame lists, chunks, output patterns  seeds: corpus/, the tests, examples
#   point_list        coords --cage / --points files        seeds: corpus/
#   image_header      the PNG / EXR header reader           seeds: fuzz_seeds (PNG and EXR)
#   png               the direct PNG reader (libpng)        seeds: fuzz_seeds
#   exr               the direct EXR reader (OpenEXR)       seeds: fuzz_seeds
#   coordinate_cache  --cache DIR entries                   seeds: fuzz_seeds (real entries)
#   trace_cache       traced-cage cache entries             seeds: fuzz_seeds (real entries)
# fuzz_seeds (built here) writes small files with morphox's own writers. The text targets use
# scene.dict, the image ones image.dict. libpng and OpenEXR are Debian's, not instrumented:
# their bugs are found only where they crash, or where they misuse memory morphox gave them.
# Reproduce a finding with: build-fuzz/tools/fuzz/fuzz_<target> <reproducer file>
set -euo pipefail

seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] ||
  targets=(scene overrides frame_spec point_list image_header png exr coordinate_cache trace_cache)

root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build-fuzz
work=$build/fuzz  # working corpora and findings; the committed seeds stay untouched
fuzz_dir=$root/tools/fuzz

launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMORPHOX_FUZZ=ON \
  -DMORPHOX_BUILD_TESTS=OFF -DMORPHOX_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
ninja -C "$build" -j2 morphox_fuzzers

# Seeds: the committed ones plus inputs taken from the examples and the tests.
seed() {  # seed <target> <name> <text>
  printf '%s\n' "$3" > "$work/corpus/$1/seed_$2"
}
for t in "${targets[@]}"; do
  mkdir -p "$work/corpus/$t" "$work/findings/$t"
  if [[ -d $fuzz_dir/corpus/$t ]]; then
    cp "$fuzz_dir/corpus/$t"/* "$work/corpus/$t/"
  fi
  case $t in
    image_header | png | exr | coordinate_cache | trace_cache)
      "$build/tools/fuzz/fuzz_seeds" "$t" "$work/corpus/$t" ;;
  esac
done
if [[ -d $work/corpus/scene ]]; then
  for f in "$root"/examples/*/*.yaml; do
    cp "$f" "$work/corpus/scene/example_$(basename "$(dirname "$f")")_$(basename "$f")"
  done
fi
if [[ -d $work/corpus/overrides ]]; then
  n=0
  # The KEY=VALUE literals of the override tests.
  while IFS= read -r o; do
    seed overrides "test$((n++))" "$o"
  done < <(grep -ho '"[a-z_]*\.[a-z_.0-9]*\(\[[0-9]*\]\)\?[a-z_.]*=[^"]*"' \
             "$root"/tests/scene/*.cpp "$root"/tests/tools/*.cpp | tr -d '"' | sort -u)
fi
if [[ -d $work/corpus/frame_spec ]]; then
  n=0
  # Frame lists and patterns from the tests and the examples' `frames:` / `path:`.
  while IFS= read -r s; do
    seed frame_spec "test$((n++))" "$s"$'\n1/1\nf.####.png'
  done < <({ grep -ho 'parse_frame_spec("[^"]*")' "$root"/tests -r | sed 's/.*("\(.*\)")/\1/'
             grep -ho '^ *frames: .*' "$root"/examples/*/*.yaml | sed 's/.*frames: //'; } | sort -u)
  while IFS= read -r p; do
    seed frame_spec "test$((n++))" $'1-4\n2/3\n'"$p"
  done < <(grep -ho 'expand_frame_pattern("[^"]*"' "$root"/tests -r | sed 's/.*("//; s/"$//' | sort -u)
fi

# A timeout on a loaded machine may be the machine, not the input: a reported timeout is run again
# alone, and only one that is still slower than 1 s there counts. Fuzzing then carries on for
# the rest of the target's time.
reproduces() {  # reproduces <target> <unit>
  ! "$build/tools/fuzz/fuzz_$1" -timeout=1 -rss_limit_mb=2048 "$2" > /dev/null 2>&1
}

status=0
for t in "${targets[@]}"; do
  echo "== fuzz_$t: ${seconds} s"
  log=$work/findings/$t/log.txt
  # Findings of an earlier run must not count for this one.
  rm -f "$work/findings/$t"/{crash,leak,timeout,oom,slow-unit}-*
  : > "$log"
  case $t in
    image_header | png | exr) dict=(-dict="$fuzz_dir/image.dict") ;;
    coordinate_cache | trace_cache) dict=() ;;  # binary entries: no words to offer
    *) dict=(-dict="$fuzz_dir/scene.dict") ;;
  esac
  end=$((SECONDS + seconds))
  failed=0
  while ((SECONDS < end)); do
    # A watchdog: libFuzzer reports a timeout from its SIGALRM handler, which allocates; if the
    # alarm lands inside the sanitizer's allocator the process deadlocks and never exits.
    budget=$((end - SECONDS))
    timeout -s KILL $((budget + 120)) "$build/tools/fuzz/fuzz_$t" "$work/corpus/$t" \
      "${dict[@]}" -max_total_time=$budget -timeout=1 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/findings/$t/" \
      >> "$log" 2>&1 && break
    if (($? == 137)); then
      echo "   fuzz_$t hung (deadlocked reporting a timeout); killed by the watchdog" | tee -a "$log"
      failed=1
      break
    fi
    spurious=()
    for f in "$work/findings/$t"/timeout-*; do
      [[ -e $f ]] || continue
      if reproduces "$t" "$f"; then
        failed=1
      else
        spurious+=("$f")
      fi
    done
    if ((failed)) || ! ls "$work/findings/$t"/timeout-* > /dev/null 2>&1 ||
       ls "$work/findings/$t"/{crash,leak,oom,slow-unit}-* > /dev/null 2>&1; then
      failed=1
      break
    fi
    echo "   a timeout that does not recur when run alone (machine load); fuzzing on"
    rm -f "${spurious[@]}"
  done
  if ((failed)); then
    status=1
    echo "fuzz_$t FAILED (log: $log)"
    grep -E '^==[0-9]+==ERROR|SUMMARY|runtime error|Test unit written|ALARM|out-of-memory' "$log" |
      head -8 || true
    for f in "$work/findings/$t"/{crash,leak,timeout,oom}-*; do
      if [[ -e $f ]]; then echo "reproducer: $f"; fi
    done
  else
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
    grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1 || true
  fi
done
if [[ $status -eq 0 ]]; then
  echo "fuzz: nothing found"
fi
exit $status
