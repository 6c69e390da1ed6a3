# The morphox program is built on libmorphox (morphox_shared) and the public headers alone
# (cmake/layers.cmake lets tools/morphox include nothing else).
add_executable(morphox
  morphox/cage_command.cpp
  morphox/check_command.cpp
  morphox/common.cpp
  morphox/coords_command.cpp
  morphox/fields_command.cpp
  morphox/init_command.cpp
  morphox/main.cpp
  morphox/point_list.cpp
  morphox/poses_command.cpp
  morphox/preview_command.cpp
  morphox/progress.cpp
  morphox/render_command.cpp
  morphox/signals.cpp
  morphox/verify_command.cpp)
target_include_directories(morphox PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphox PRIVATE morphox_shared CLI11::CLI11 morphox_warnings)
# libmorphox.so.0 is found beside the program (build/tools) or in the installed layout's
# lib/ (bin/../lib): one RPATH for both, so the build tree's program is the installed one.
set_target_properties(morphox PROPERTIES
  BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
if(MORPHOX_PRECOMPILE_HEADERS)
  # CLI11 2.1 is header-only and defines its validators in every file that includes it, so
  # the files that do not use it must not get it from the precompiled header either.
  target_precompile_headers(morphox PRIVATE <CLI/CLI.hpp>)
  set_source_files_properties(morphox/point_list.cpp morphox/progress.cpp morphox/signals.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
option(MORPHOX_UNITY_CLI "Compile the morphox program's command files in two unity batches" OFF)
if(MORPHOX_UNITY_CLI)
  # CLI11 is most of every command file's compile time; compiling the command files in two
  # batches (one per core of a small CI machine) parses it twice instead of eleven times. The
  # files without CLI11 stay separate.
  set_target_properties(morphox PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  set_source_files_properties(morphox/point_list.cpp morphox/progress.cpp morphox/signals.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
# OpenImageIO is loaded at run time from the module beside libmorphox (image_module.h).
add_dependencies(morphox morphox_image_oiio)

morphox_add_layer(morphox_make_examples PROGRAM SOURCES make_examples/make_examples.cpp)
add_dependencies(morphox_make_examples morphox_image_oiio)

if(MORPHOX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
