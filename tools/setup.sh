#!/usr/bin/env bash
# Installs the Debian 12 packages morphox needs (when run as root and some are missing),
# then configures and builds everything into build/. Safe to run again: it only does what
# is missing or out of date.
#
# Under CI (CI=true, which CI services and .ci/run set) or with MORPHOX_SANITIZED_SUITE=1 it
# also builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ and registers that build in build/ as the CTest entry `sanitized_suite`, so that
# `ctest --test-dir build` runs the sanitized suite as well. It uses GCC, the compiler of the
# Release build: Debian's clang-14 would compile the CGAL-heavy files in two thirds of the time,
# but it rejects C++20 the tree uses (lambdas capturing structured bindings).
set -euo pipefail
cd "$(dirname "$0")/.."

sanitized=0
if [[ ${CI:-} == true || ${MORPHOX_SANITIZED_SUITE:-} == 1 ]]; then
  sanitized=1
fi

packages=(
  build-essential cmake ninja-build pkg-config
  libopenimageio-dev openimageio-tools libopenexr-dev libyaml-cpp-dev libtbb-dev
  libeigen3-dev libcgal-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: missing Debian packages: ${missing[*]} (run as root, or install them)" >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
if ((sanitized)); then
  if [[ ! -f build-asan/CMakeCache.txt ]]; then
    # -O1: the sanitized suite runs in about twice the Release time instead of five times
    # at -O0; -g1 gives reports file:line stacks at little compile cost.
    cmake -S . -B build-asan -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DMORPHOX_SANITIZE=address,undefined -DMORPHOX_BUILD_BENCH=OFF >/dev/null
  fi
  cmake -S . -B build -DMORPHOX_SANITIZED_BUILD="$PWD/build-asan" >/dev/null
fi
cmake --build build -j "$(nproc)"
if ((sanitized)); then
  cmake --build build-asan -j "$(nproc)" --target morphox_tests
fi
