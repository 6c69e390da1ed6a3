# `cmake --install` to a fresh prefix, then <prefix>/bin/morphox renders frames of an example,
# which must be byte-identical to the build tree's executable's: the installed executable finds
# libmorphox in <prefix>/lib (its RPATH), which finds its OpenImageIO module in
# <prefix>/lib/morphox. CTest entry `install_layout` (label install):
#   cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DBUILD_MORPHOX=… -DWORK_DIR=… -P install_test.cmake
foreach(var BUILD_DIR SOURCE_DIR BUILD_MORPHOX WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake: -D${var}=… is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE status OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status}):\n${log}")
endif()
foreach(installed bin/morphox lib/libmorphox.so.0 lib/morphox/libmorphox_image_oiio.so)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "cmake --install did not install ${installed}:\n${log}")
  endif()
endforeach()

set(scene "${SOURCE_DIR}/examples/01_star_to_circle/scene.yaml")
foreach(which build installed)
  if(which STREQUAL "build")
    set(binary "${BUILD_MORPHOX}")
  else()
    set(binary "${prefix}/bin/morphox")
  endif()
  # The module is looked for beside the executable: no variable may point elsewhere.
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=MORPHOX_IMAGE_MODULE
            "${binary}" render "${scene}" --frames 1,24,48 --progress none
            -o "${WORK_DIR}/${which}/f.####.png"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${binary} render failed (${status}):\n${out}${err}")
  endif()
endforeach()
foreach(frame 0001 0024 0048)
  file(SHA256 "${WORK_DIR}/build/f.${frame}.png" expected)
  file(SHA256 "${WORK_DIR}/installed/f.${frame}.png" actual)
  if(NOT expected STREQUAL actual)
    message(FATAL_ERROR "frame ${frame} differs between the build tree and the installed morphox")
  endif()
endforeach()
# The prefix stays for api_example (which builds a program against it); the frames go.
file(REMOVE_RECURSE "${WORK_DIR}/build" "${WORK_DIR}/installed")
message(STATUS "installed morphox renders the same frames as the build tree's")
