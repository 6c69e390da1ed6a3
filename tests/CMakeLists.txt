# The suite: one object library per folder of tests/, each built on exactly the layers that
# cmake/layers.cmake names for it (the layer it tests and, for fixtures, what it states), and
# one GoogleTest executable linking them all. A test reaching past its folder's layers fails
# the layer check (layer_order) like product code.
#   morphox_add_test_layer(<target> FOLDER <folder under tests/> [READS_FILES]
#                          [LINK <libraries>...] SOURCES <files>...)
# READS_FILES: the tests read and write images with OpenImageIO and OpenEXR directly, to check
# the renderer's files independently of its own image_io. LINK: libraries linked without
# their headers being allowed (the API tests link morphox_api but see only include/morphox/).
add_library(morphox_test_support INTERFACE)
# libzip: tests/layered_files.h writes OpenRaster files.
target_link_libraries(morphox_test_support INTERFACE morphox_public GTest::gtest PkgConfig::LIBZIP)
# What tests/test_support.h's kSanitized says: timings of an instrumented build (and of the
# instrumented morphox the CLI tests run) say nothing about a release build's.
if(MORPHOX_SANITIZE)
  target_compile_definitions(morphox_test_support INTERFACE MORPHOX_SANITIZED=1)
endif()

function(morphox_add_test_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "READS_FILES" "FOLDER" "LINK;SOURCES")
  list(TRANSFORM arg_SOURCES PREPEND ${arg_FOLDER}/)
  add_library(${target} OBJECT ${arg_SOURCES})
  get_property(layers GLOBAL PROPERTY MORPHOX_LAYER_DEPS_${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${layers} ${arg_LINK} PRIVATE morphox_warnings)
  if(arg_READS_FILES)
    target_link_libraries(${target} PUBLIC OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
  endif()
  target_compile_definitions(${target} PRIVATE
    MORPHOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MORPHOX_BINARY="$<TARGET_FILE:morphox>"
    MORPHOX_LIBRARY="$<TARGET_SONAME_FILE:morphox_shared>"
    MORPHOX_MAKE_EXAMPLES="$<TARGET_FILE:morphox_make_examples>")
  if(MORPHOX_PRECOMPILE_HEADERS)
    # One precompiled header for the whole suite (same flags and definitions everywhere).
    if(TARGET morphox_tests_core AND NOT target STREQUAL morphox_tests_core)
      target_precompile_headers(${target} REUSE_FROM morphox_tests_core)
    else()
      target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <cmath> <filesystem>
                                <functional> <optional> <span> <string> <vector>)
    endif()
  endif()
endfunction()

morphox_add_test_layer(morphox_tests_core FOLDER core SOURCES
  atomic_file_test.cpp
  cache_file_test.cpp
  geometry_test.cpp
  memory_policy_test.cpp
  ordered_sum_test.cpp
  output_target_test.cpp
  parallel_test.cpp
  polygon_test.cpp
  temp_registry_test.cpp)
morphox_add_test_layer(morphox_tests_scene FOLDER scene SOURCES
  arap_interpolation_test.cpp
  compression_test.cpp
  coordinate_range_test.cpp
  easing_test.cpp
  example_scenes_test.cpp
  enum_names_test.cpp
  frame_chunk_test.cpp
  frame_spec_test.cpp
  fuzz_regression_test.cpp
  hermite_test.cpp
  layers_test.cpp
  pose_ops_test.cpp
  read_cage_test.cpp
  read_layers_test.cpp
  read_output_test.cpp
  read_pose_test.cpp
  read_settings_test.cpp
  read_skeleton_test.cpp
  read_timeline_test.cpp
  scene_defaults_test.cpp
  scene_harmonic_test.cpp
  scene_io_test.cpp
  scene_overrides_test.cpp
  scene_validate_test.cpp
  skeleton_test.cpp
  skinning_test.cpp
  timeline_modes_test.cpp
  timeline_test.cpp
  yaml_reader_test.cpp)
morphox_add_test_layer(morphox_tests_mesh FOLDER renderer/mesh SOURCES
  element_key_map_test.cpp
  interpolation_error_test.cpp
  refinement_criterion_test.cpp
  rest_mesh_test.cpp
  spatial_order_test.cpp
  split_choice_test.cpp)
morphox_add_test_layer(morphox_tests_coordinates FOLDER renderer/coordinates SOURCES
  green_raw_test.cpp
  green_test.cpp
  harmonic_test.cpp
  mean_value_maps_test.cpp
  mean_value_test.cpp
  vector_math_test.cpp)
morphox_add_test_layer(morphox_tests_deform FOLDER renderer/deform SOURCES
  build_coordinates_test.cpp
  coordinate_table_test.cpp
  deform_mesh_test.cpp
  pose_basis_test.cpp)
morphox_add_test_layer(morphox_tests_image FOLDER renderer/image READS_FILES SOURCES
  direct_io_test.cpp
  exr_file_test.cpp
  frame_file_test.cpp
  gif_timing_test.cpp
  image_header_test.cpp
  image_io_test.cpp
  layered_image_test.cpp
  transfer_function_test.cpp)
morphox_add_test_layer(morphox_tests_trace FOLDER renderer/trace SOURCES
  cage_polish_test.cpp
  cage_regions_test.cpp
  cell_grid_test.cpp
  run_dilation_test.cpp
  run_grid_test.cpp
  trace_cache_test.cpp
  trace_cage_test.cpp
  traced_scene_test.cpp)
morphox_add_test_layer(morphox_tests_overlay FOLDER renderer/overlay SOURCES
  overlay_test.cpp)
morphox_add_test_layer(morphox_tests_composite FOLDER renderer/composite SOURCES
  cryptomatte_test.cpp)
morphox_add_test_layer(morphox_tests_raster FOLDER renderer/raster SOURCES
  adaptive_filter_test.cpp
  ewa_test.cpp
  mesh_snapping_test.cpp
  rasterizer_test.cpp
  sampling_test.cpp)
morphox_add_test_layer(morphox_tests_cache FOLDER renderer/cache SOURCES
  coordinate_cache_test.cpp)
morphox_add_test_layer(morphox_tests_render FOLDER renderer/render READS_FILES SOURCES
  antialias_test.cpp
  band_drawing_test.cpp
  canvas_fit_test.cpp
  compression_io_test.cpp
  deformed_mesh_test.cpp
  draw_mesh_test.cpp
  filter_render_test.cpp
  frame_passes_test.cpp
  frame_renderer_test.cpp
  green_render_test.cpp
  harmonic_render_test.cpp
  inverse_render_test.cpp
  memory_estimate_test.cpp
  mesh_passes_test.cpp
  motion_blur_test.cpp
  preflight_test.cpp
  prepare_colour_test.cpp
  refinement_poses_test.cpp
  render_pose_test.cpp
  render_settings_test.cpp
  sequence_test.cpp
  layer_placement_test.cpp
  shot_frame_test.cpp
  triangle_passes_test.cpp)
morphox_add_test_layer(morphox_tests_inspect FOLDER renderer/inspect SOURCES
  coordinate_fields_test.cpp
  exact_map_test.cpp
  map_error_test.cpp
  verify_test.cpp)
morphox_add_test_layer(morphox_tests_preview FOLDER renderer/preview SOURCES
  preview_subject_test.cpp
  preview_test.cpp)
morphox_add_test_layer(morphox_tests_api FOLDER api LINK morphox_api SOURCES
  check_test.cpp
  coordinates_test.cpp
  fields_test.cpp
  files_test.cpp
  frames_test.cpp
  image_file_test.cpp
  load_test.cpp
  poses_test.cpp
  preview_test.cpp
  report_test.cpp
  scene_value_test.cpp
  shot_test.cpp)
morphox_add_test_layer(morphox_tests_tools FOLDER tools READS_FILES SOURCES
  cli_errors_test.cpp
  cli_faults_test.cpp
  cli_fields_test.cpp
  cli_green_test.cpp
  cli_image_module_test.cpp
  cli_keys_test.cpp
  cli_layered_files_test.cpp
  cli_layers_test.cpp
  cli_memory_test.cpp
  cli_ocio_test.cpp
  cli_outputs_test.cpp
  cli_preview_test.cpp
  cli_signals_test.cpp
  cli_test.cpp
  cli_trace_test.cpp
  cli_traced_example_test.cpp
  cli_verify_test.cpp
  farm_cli_test.cpp)
morphox_add_test_layer(morphox_tests_faults FOLDER faults READS_FILES SOURCES
  disk_full_test.cpp
  image_faults_test.cpp)

# The suite's environment (a cache folder of its own) and the layers' tests.
add_executable(morphox_tests test_environment.cpp)
target_link_libraries(morphox_tests PRIVATE
  morphox_tests_core morphox_tests_scene morphox_tests_mesh morphox_tests_coordinates
  morphox_tests_deform morphox_tests_image morphox_tests_trace morphox_tests_overlay
  morphox_tests_composite morphox_tests_raster morphox_tests_cache morphox_tests_render
  morphox_tests_inspect morphox_tests_preview morphox_tests_api morphox_tests_tools morphox_tests_faults
  GTest::gtest_main)
add_dependencies(morphox_tests morphox morphox_make_examples)
# The tests call image_io.h, which loads the OIIO module from beside the test executable.
morphox_image_module_beside(morphox_tests)

# One CTest entry for the whole GoogleTest binary: every test process loads OpenImageIO's
# ~260 shared libraries, which made one process per test (gtest_discover_tests) spend most
# of the suite's time starting up. Run a subset with
#   build/tests/morphox_tests --gtest_filter='MeanValue*'
add_test(NAME morphox_tests COMMAND morphox_tests --gtest_brief=0)
set_tests_properties(morphox_tests PROPERTIES LABELS unit TIMEOUT 1500)

# Farm rendering on a real scheduler: a one-node Slurm cluster on localhost renders
# examples/01_star_to_circle as a 4-task job array (installs slurm-wlm and munge; needs root,
# otherwise skipped). Run alone with `ctest --test-dir build -L slurm`.
add_test(NAME slurm_array_render
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/slurm_array_test.sh $<TARGET_FILE:morphox>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array_render PROPERTIES LABELS slurm TIMEOUT 300 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)

# The Python module's tests (tests/python/, pytest from Debian's python3-pytest) against the
# module of this build (build/python) and the morphox program (the CLI's frames they compare
# with). No .pyc or pytest cache is written into the source tree.
if(MORPHOX_BUILD_PYTHON)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MORPHOX_BINARY=$<TARGET_FILE:morphox>")
endif()

# No include reaches past the layer order (cmake/layers.cmake).
add_test(NAME layer_order
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layer_order PROPERTIES LABELS unit)
# ... and the check does fail on an upward include (a fixture tree with one).
add_test(NAME layer_order_detects_upward_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/tests/data/layer_violation
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layer_order_detects_upward_include PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "renderer/mesh/upward.h: includes \"renderer/render/prepare.h\", but morphox_mesh")

# The installed layout: `cmake --install` to a temporary prefix, then render from there and
# compare with the build tree's frames. Run alone with `ctest --test-dir build -L install`.
set(_install_python "")
if(MORPHOX_BUILD_PYTHON)
  set(_install_python -DPYTHON=${Python3_EXECUTABLE})  # the module is installed and tried too
endif()
add_test(NAME install_layout
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_MORPHOX=$<TARGET_FILE:morphox>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_layout
                 ${_install_python}
                 -P ${PROJECT_SOURCE_DIR}/tests/tools/install_test.cmake)
set_tests_properties(install_layout PROPERTIES LABELS install TIMEOUT 120
                     FIXTURES_SETUP installed_prefix)
add_test(NAME api_example
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_layout/prefix
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/api_example -DCXX=${CMAKE_CXX_COMPILER}
                 -P ${PROJECT_SOURCE_DIR}/tests/tools/api_example_test.cmake)
set_tests_properties(api_example PROPERTIES LABELS install TIMEOUT 300
                     FIXTURES_REQUIRED installed_prefix)

# The suite again, built with AddressSanitizer and UndefinedBehaviorSanitizer in the build
# folder MORPHOX_SANITIZED_BUILD names (tools/setup.sh makes build-asan/ under CI). Tests that
# only repeat a render at a larger size are left out to keep the entry within a few minutes;
# every render path (forward, inverse, harmonic, Green, passes, CLI frames) stays in.
set(MORPHOX_SANITIZED_BUILD "" CACHE PATH
    "A -DMORPHOX_SANITIZE=address,undefined build folder whose suite ctest also runs")
if(MORPHOX_SANITIZED_BUILD)
  set(_slow_under_sanitizers "FarmCli.SigtermMidRender*")
  add_test(NAME sanitized_suite
           COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/sanitized_suite.sh ${MORPHOX_SANITIZED_BUILD}
                   "*-${_slow_under_sanitizers}")
  set_tests_properties(sanitized_suite PROPERTIES LABELS sanitize TIMEOUT 1500)
endif()

# Every library, header, CMake package and program the configure found on this machine, and
# every header and library the build used, is in a Debian package tools/setup.sh installs or
# one those depend on (tests/tools/package_closure.sh), so a package missing from setup.sh's
# list fails here and not only on a fresh machine. The list is the one setup.sh installs for a
# build like this one: with tools/bench (a developer's) or without (CI's), with the sanitized
# build (whose paths are checked too) or without.
set(_package_closure_builds --build ${PROJECT_BINARY_DIR})
if(MORPHOX_BUILD_BENCH)
  set(_package_closure_mode CI=unset:)
else()
  set(_package_closure_mode CI=set:true)
endif()
if(MORPHOX_SANITIZED_BUILD)
  list(APPEND _package_closure_builds --build ${MORPHOX_SANITIZED_BUILD})
  list(APPEND _package_closure_mode MORPHOX_SANITIZED_SUITE=set:1)
else()
  list(APPEND _package_closure_mode MORPHOX_SANITIZED_SUITE=unset:)
endif()
add_test(NAME package_closure
         COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/package_closure.sh
                 --setup ${PROJECT_SOURCE_DIR}/tools/setup.sh --ignore ${PROJECT_SOURCE_DIR}
                 ${_package_closure_builds})
set_tests_properties(package_closure PROPERTIES LABELS unit TIMEOUT 60
                     ENVIRONMENT_MODIFICATION "${_package_closure_mode}")
# ... and the check does fail on a fixture that finds a header outside its package list's
# closure and a file in no package (tests/data/package_check/CMakeCache.txt says what passes).
set(_package_check ${PROJECT_SOURCE_DIR}/tests/data/package_check)
add_test(NAME package_closure_detects_outside_package
         COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/package_closure.sh
                 --packages ${_package_check}/packages --cache ${_package_check}/CMakeCache.txt
                 --paths ${_package_check}/found_paths.txt)
set_tests_properties(package_closure_detects_outside_package PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "/usr/include/eigen3 \\(EIGEN3_INCLUDE_DIR in [^)]*\\): in libeigen3-dev, outside [^\n]*\n[^\n]*/var/lib/dpkg/status \\(HAND_INSTALLED_LIBRARY in [^)]*\\): in no Debian package[^\n]*\n[^\n]*/usr/include/eigen3/Eigen/Core \\(Fixture::fixture INTERFACE_INCLUDE_DIRECTORIES in [^)]*\\): in libeigen3-dev, outside [^\n]*\npackage_closure: FAILED: 3 of 6 paths checked \\(1 absent here\\)")
