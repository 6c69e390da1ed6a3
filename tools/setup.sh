#!/usr/bin/env bash
# Installs the Debian 12 packages morphox needs (when run as root and some are missing),
# then configures and builds everything into build/. Safe to run again: it only does what
# is missing or out of date.
#
# Under CI (CI=true, which CI services and .ci/run set) or with MORPHOX_SANITIZED_SUITE=1 it
# also builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-asan/ and registers that build in build/ as the CTest entry `sanitized_suite`, so that
# `ctest --test-dir build` runs the sanitized suite as well. The sanitized build uses Debian's
# clang-14, which compiles the CGAL-, CLI11- and GoogleTest-heavy files faster than GCC.
#
# CI builds from scratch on a fresh machine (no ccache) and only runs the tests, so under
# CI=true build/ leaves out tools/bench (no test runs it) and the packages only developers use
# (Google Benchmark, OpenImageIO's command-line tools), and both builds precompile the heavy
# headers (MORPHOX_PRECOMPILE_HEADERS) and compile the morphox program's command files in two
# unity batches (MORPHOX_UNITY_CLI; a third of the CPU time of one file each).
#
#   tools/setup.sh                   install, configure, build
#   tools/setup.sh --print-packages  print the Debian packages of this mode, one a line, and
#                                    exit (the CTest entry `package_closure` reads them)
set -euo pipefail
cd "$(dirname "$0")/.."

print_packages=0
case ${1:-} in
  --print-packages) print_packages=1 ;;
  '') ;;
  *)
    echo "usage: tools/setup.sh [--print-packages]" >&2
    exit 2
    ;;
esac

ci=0
if [[ ${CI:-} == true ]]; then
  ci=1
fi
sanitized=$ci
if [[ ${MORPHOX_SANITIZED_SUITE:-} == 1 ]]; then
  sanitized=1
fi

# What the build and the tests need (ffmpeg: the preview video tests; libzip and pugixml:
# OpenRaster files; pybind11, python3-dev, numpy and pytest: the Python module and its tests,
# built for Debian's /usr/bin/python3). Every library, header
# and CMake package the build finds must come from these packages or their dependencies (the
# CTest entry `package_closure` checks it).
packages=(
  build-essential cmake ninja-build pkg-config
  libopenimageio-dev libopenexr-dev libyaml-cpp-dev libtbb-dev libpng-dev
  libeigen3-dev libcgal-dev libcli11-dev libgtest-dev libgmock-dev libsleef-dev
  libzip-dev libpugixml-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  ffmpeg
)
if ((!ci)); then
  # tools/bench, and oiiotool for looking at frames (docs/passes.md).
  packages+=(libbenchmark-dev openimageio-tools)
fi
if ((sanitized)); then
  # The sanitizers' runtime (libclang_rt.asan, ubsan), which clang-14 only recommends.
  packages+=(clang-14 libclang-rt-14-dev)
fi
if ((print_packages)); then
  printf '%s\n' "${packages[@]}"
  exit 0
fi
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
  dpkg_options=()
  if ((ci)); then
    # A throwaway machine: dpkg need not fsync every unpacked file.
    dpkg_options=(-o Dpkg::Options::=--force-unsafe-io)
  fi
  apt-get install -y -qq --no-install-recommends "${dpkg_options[@]}" "${missing[@]}" >/dev/null
fi

ci_options=()
if ((ci)); then
  ci_options=(-DMORPHOX_BUILD_BENCH=OFF -DMORPHOX_PRECOMPILE_HEADERS=ON -DMORPHOX_UNITY_CLI=ON)
fi

# Whether build folder $1 needs configuring: no cache, no generated build (a first configure
# that failed leaves a cache but no build.ninja), or a cache newer than build.ninja (the last
# configure failed after changing the cache: CMake rewrites the cache only when it changes,
# and build.ninja on every configure that succeeds).
needs_configure() {
  [[ ! -f $1/CMakeCache.txt || ! -f $1/build.ninja || $1/CMakeCache.txt -nt $1/build.ninja ]]
}

if needs_configure build; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${ci_options[@]}" >/dev/null
fi
if ((sanitized)); then
  if needs_configure build-asan; then
    # -O1: the sanitized suite runs in about twice the Release time instead of five times
    # at -O0; -gline-tables-only gives reports file:line stacks at little compile cost.
    CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
      -DMORPHOX_SANITIZE=address,undefined -DMORPHOX_BUILD_BENCH=OFF "${ci_options[@]}" >/dev/null
  fi
  cmake -S . -B build -DMORPHOX_SANITIZED_BUILD="$PWD/build-asan" >/dev/null
fi
cmake --build build -j "$(nproc)"
if ((sanitized)); then
  cmake --build build-asan -j "$(nproc)" --target morphox_tests
fi
