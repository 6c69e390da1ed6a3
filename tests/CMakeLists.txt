add_executable(morphox_tests
  api/load_test.cpp
  api/shot_test.cpp
  core/atomic_file_test.cpp
  core/geometry_test.cpp
  core/memory_policy_test.cpp
  core/ordered_sum_test.cpp
  core/parallel_test.cpp
  core/polygon_test.cpp
  scene/arap_interpolation_test.cpp
  scene/compression_test.cpp
  scene/coordinate_range_test.cpp
  scene/easing_test.cpp
  scene/enum_names_test.cpp
  scene/frame_chunk_test.cpp
  scene/frame_spec_test.cpp
  scene/fuzz_regression_test.cpp
  scene/hermite_test.cpp
  scene/pose_ops_test.cpp
  scene/read_cage_test.cpp
  scene/read_output_test.cpp
  scene/read_pose_test.cpp
  scene/read_settings_test.cpp
  scene/read_timeline_test.cpp
  scene/scene_defaults_test.cpp
  scene/scene_harmonic_test.cpp
  scene/scene_io_test.cpp
  scene/scene_overrides_test.cpp
  scene/scene_validate_test.cpp
  scene/timeline_modes_test.cpp
  scene/timeline_test.cpp
  scene/yaml_reader_test.cpp
  renderer/coordinates/green_raw_test.cpp
  renderer/coordinates/green_test.cpp
  renderer/coordinates/harmonic_test.cpp
  renderer/coordinates/mean_value_maps_test.cpp
  renderer/coordinates/mean_value_test.cpp
  renderer/coordinates/vector_math_test.cpp
  renderer/cache/coordinate_cache_test.cpp
  renderer/deform/build_coordinates_test.cpp
  renderer/deform/coordinate_table_test.cpp
  renderer/deform/deform_mesh_test.cpp
  renderer/deform/pose_basis_test.cpp
  renderer/render/refinement_poses_test.cpp
  renderer/image/image_header_test.cpp
  renderer/image/compression_io_test.cpp
  renderer/image/image_io_test.cpp
  renderer/image/gif_timing_test.cpp
  renderer/image/transfer_function_test.cpp
  renderer/image/direct_io_test.cpp
  renderer/image/exr_file_test.cpp
  renderer/inspect/coordinate_fields_test.cpp
  renderer/inspect/exact_map_test.cpp
  renderer/inspect/map_error_test.cpp
  renderer/inspect/verify_test.cpp
  renderer/mesh/element_key_map_test.cpp
  renderer/mesh/interpolation_error_test.cpp
  renderer/mesh/refinement_criterion_test.cpp
  renderer/mesh/rest_mesh_test.cpp
  renderer/mesh/spatial_order_test.cpp
  renderer/mesh/split_choice_test.cpp
  renderer/raster/adaptive_filter_test.cpp
  renderer/raster/ewa_test.cpp
  renderer/raster/mesh_snapping_test.cpp
  renderer/raster/rasterizer_test.cpp
  renderer/raster/sampling_test.cpp
  renderer/render/antialias_test.cpp
  renderer/render/band_drawing_test.cpp
  renderer/render/deformed_mesh_test.cpp
  renderer/render/draw_mesh_test.cpp
  renderer/render/frame_passes_test.cpp
  renderer/render/filter_render_test.cpp
  renderer/render/frame_renderer_test.cpp
  renderer/render/green_render_test.cpp
  renderer/render/harmonic_render_test.cpp
  renderer/render/inverse_render_test.cpp
  renderer/render/memory_estimate_test.cpp
  renderer/render/mesh_passes_test.cpp
  renderer/render/motion_blur_test.cpp
  renderer/render/prepare_colour_test.cpp
  renderer/render/render_pose_test.cpp
  renderer/render/render_scene_test.cpp
  renderer/render/render_settings_test.cpp
  renderer/render/sequence_test.cpp
  faults/disk_full_test.cpp
  faults/image_faults_test.cpp
  tools/cli_errors_test.cpp
  tools/cli_faults_test.cpp
  renderer/overlay/overlay_test.cpp
  renderer/preview/preview_test.cpp
  renderer/trace/cage_polish_test.cpp
  renderer/trace/cage_regions_test.cpp
  renderer/trace/cell_grid_test.cpp
  renderer/trace/trace_cage_test.cpp
  renderer/trace/traced_scene_test.cpp
  tools/cli_fields_test.cpp
  tools/cli_keys_test.cpp
  tools/cli_memory_test.cpp
  tools/cli_green_test.cpp
  tools/cli_image_module_test.cpp
  tools/cli_test.cpp
  tools/cli_trace_test.cpp
  tools/cli_traced_example_test.cpp
  tools/cli_preview_test.cpp
  tools/cli_ocio_test.cpp
  tools/cli_verify_test.cpp
  tools/farm_cli_test.cpp
)
target_include_directories(morphox_tests PRIVATE ${PROJECT_SOURCE_DIR})
# Tests read and write images with OpenImageIO directly, to check the renderer's files
# independently of its own image_io (which stays the only product code using OIIO).
target_link_libraries(morphox_tests PRIVATE morphox_api morphox_preview GTest::gtest_main
                      OpenImageIO::OpenImageIO OpenEXR::OpenEXR morphox_warnings)
target_compile_definitions(morphox_tests PRIVATE
  MORPHOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MORPHOX_BINARY="$<TARGET_FILE:morphox>"
  MORPHOX_MAKE_EXAMPLES="$<TARGET_FILE:morphox_make_examples>")
add_dependencies(morphox_tests morphox morphox_make_examples)
if(MORPHOX_PRECOMPILE_HEADERS)
  target_precompile_headers(morphox_tests PRIVATE <gtest/gtest.h> <cmath> <filesystem> <functional>
                            <optional> <span> <string> <vector>)
endif()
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
add_test(NAME install_layout
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_MORPHOX=$<TARGET_FILE:morphox>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_layout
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
