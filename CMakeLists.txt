cmake_minimum_required(VERSION 3.25)
project(morphox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MORPHOX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MORPHOX_BUILD_BENCH "Build tools/bench (needs Google Benchmark)" ON)
# Precompiled headers for the targets whose every file parses a heavy header (CLI11 in the
# morphox program, GoogleTest in the suite). Off by default: ccache does not cache a compile
# that uses a precompiled header unless told to (sloppiness=pch_defines,time_macros), so it
# would slow the incremental builds of developers; tools/setup.sh turns it on under CI, which
# builds from scratch without ccache.
option(MORPHOX_PRECOMPILE_HEADERS "Precompile CLI11 and GoogleTest for the targets using them" OFF)
# libFuzzer targets (tools/fuzz, run by tools/fuzz/run.sh): configure with
# CC=clang-14 CXX=clang++-14; every target is then built with ASan and UBSan.
option(MORPHOX_FUZZ "Build the libFuzzer targets of tools/fuzz (needs clang)" OFF)
# -DMORPHOX_SANITIZE=address,undefined: every target built with those sanitizers.
include(cmake/sanitize.cmake)
# The `morphox` Python module (python/, docs/python.md): pybind11 and Debian's python3. Not in
# instrumented builds (sanitizers, fuzzing): Python cannot load a module that needs their
# runtime, and no test would run it there.
if(MORPHOX_SANITIZE OR MORPHOX_FUZZ)
  set(_morphox_python_default OFF)
else()
  set(_morphox_python_default ON)
endif()
option(MORPHOX_BUILD_PYTHON "Build the morphox Python module (needs pybind11 and python3-dev)"
       ${_morphox_python_default})
# Debian's interpreter, whose numpy and pytest setup.sh installs: a python3 earlier on PATH (a
# pyenv, a virtualenv) may be another installation without them.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")

find_package(yaml-cpp 0.7 REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)
# Debian 12's OpenImageIO config names /usr/include/opencv4 even when OpenCV is absent;
# drop include paths that do not exist so CMake accepts the target.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_dirs OpenImageIO::OpenImageIO ${_prop})
  if(_dirs)
    set(_kept "")
    foreach(_dir IN LISTS _dirs)
      if(EXISTS "${_dir}")
        list(APPEND _kept "${_dir}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_kept}")
  endif()
endforeach()
find_package(OpenEXR 3.1 REQUIRED)
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# OpenRaster layers (renderer/image/ora_file.cpp): the zip and its stack.xml. libzip through
# pkg-config: Debian 12's CMake package for it names the tools of another package (zipcmp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip>=1.7)
find_package(pugixml 1.13 REQUIRED)
# SLEEF ships no CMake configuration: cmake/FindSleef.cmake.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Sleef REQUIRED)
# What the configure found, written to build/found_paths.txt for the CTest entry
# `package_closure` (every path is in a Debian package that tools/setup.sh installs).
include(cmake/found_paths.cmake)

# libmorphox exports only what include/morphox/ marks MORPHOX_API, and every layer is linked
# into it, so all code is position-independent with hidden symbols.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# Warnings for the project's own targets only.
add_library(morphox_warnings INTERFACE)
# GCC 12's -Wmissing-field-initializers fires on designated initializers that leave members at
# their defaults (`{.depth = OutputDepth::half}`), which is how the public option structs are
# meant to be filled.
target_compile_options(morphox_warnings
  INTERFACE -Wall -Wextra -Wpedantic -Wno-sign-compare -Wno-missing-field-initializers)

# The layers (cmake/layers.cmake), checked at configure time and by the test suite.
include(cmake/layer_rules.cmake)
include(cmake/layers.cmake)
morphox_check_layers(${PROJECT_SOURCE_DIR})

if(MORPHOX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MORPHOX_FUZZ needs clang: configure with CC=clang-14 CXX=clang++-14")
  endif()
  # Instrument every library the fuzzers link; the fuzz targets add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
add_subdirectory(include)
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(renderer)
add_subdirectory(api)
add_subdirectory(tools)
if(MORPHOX_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MORPHOX_FUZZ)
  add_subdirectory(tools/fuzz)
endif()

# `cmake --install build --prefix <dir>`: <dir>/bin/morphox (which finds <dir>/lib/libmorphox.so.0
# through its RPATH) and the OpenImageIO module libmorphox loads on first use,
# <dir>/lib/morphox/libmorphox_image_oiio.so (found relative to the library).
install(TARGETS morphox RUNTIME DESTINATION bin)
install(TARGETS morphox_image_oiio LIBRARY DESTINATION ${MORPHOX_IMAGE_MODULE_INSTALL_DIR})
# The library: <dir>/include/morphox/*.h, <dir>/lib/libmorphox.so.0, its CMake package
# (find_package(morphox CONFIG), target morphox::morphox) and pkg-config file (docs/api.md).
include(cmake/install_library.cmake)

if(MORPHOX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
