# The example program examples/api/render_frame.cpp built against the INSTALLED library (the
# prefix install_layout made), once through its CMake package and once through pkg-config;
# each renders frame 24 of example 01 into memory and writes it as a float EXR, which must be
# the CLI's float EXR of that frame byte for byte. CTest entry `api_example`:
#   cmake -DSOURCE_DIR=… -DPREFIX=… -DWORK_DIR=… -DCXX=… -P api_example_test.cmake
foreach(var SOURCE_DIR PREFIX WORK_DIR CXX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "api_example_test.cmake: -D${var}=… is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR "${shown} failed (${status}):\n${out}${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

foreach(header morphox/morphox.h morphox/shot.h morphox/scene.h)
  if(NOT EXISTS "${PREFIX}/include/${header}")
    message(FATAL_ERROR "the installed package has no ${header}")
  endif()
endforeach()
file(GLOB_RECURSE installed_headers RELATIVE "${PREFIX}/include" "${PREFIX}/include/*.h")
foreach(header IN LISTS installed_headers)
  if(NOT header MATCHES "^morphox/")
    message(FATAL_ERROR "an internal header was installed: ${header}")
  endif()
endforeach()

# Through the CMake package.
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/api" -B "${WORK_DIR}/cmake-build" -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_PREFIX_PATH=${PREFIX}")
run(${CMAKE_COMMAND} --build "${WORK_DIR}/cmake-build")
# Through pkg-config.
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PKG_CONFIG_PATH=${PREFIX}/lib/pkgconfig"
                        pkg-config --cflags --libs morphox
                RESULT_VARIABLE status OUTPUT_VARIABLE flags ERROR_VARIABLE err
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs morphox failed:\n${err}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${CXX} -O1 "${SOURCE_DIR}/examples/api/render_frame.cpp" ${flags}
    "-Wl,-rpath,${PREFIX}/lib" -o "${WORK_DIR}/render_frame_pc")

set(scene "${SOURCE_DIR}/examples/01_star_to_circle/scene.yaml")
run(${CMAKE_COMMAND} -E env --unset=MORPHOX_IMAGE_MODULE "${PREFIX}/bin/morphox" render "${scene}"
    --frames 24 --progress none --set output.depth=float -o "${WORK_DIR}/cli.####.exr")
foreach(program cmake-build/render_frame render_frame_pc)
  run(${CMAKE_COMMAND} -E env --unset=MORPHOX_IMAGE_MODULE "${WORK_DIR}/${program}" "${scene}"
      24 "${WORK_DIR}/api.exr")
  if(NOT run_output MATCHES "frame 24: 512 x 512")
    message(FATAL_ERROR "${program} printed: ${run_output}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/cli.0024.exr"
                          "${WORK_DIR}/api.exr" RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${program}'s frame differs from the CLI's float EXR")
  endif()
endforeach()
message(STATUS "the installed library renders the CLI's frame exactly")
