# `cmake --install` to a fresh prefix, then <prefix>/bin/morphox renders frames of an example,
# which must be byte-identical to the build tree's executable's: the installed executable finds
# libmorphox in <prefix>/lib (its RPATH), which finds its OpenImageIO module in
# <prefix>/lib/morphox. CTest entry `install_layout` (label install):
#   cmake -DBUILD_DIR=… -DSOURCE_DIR=… -DBUILD_MORPHOX=… -DWORK_DIR=… [-DPYTHON=…]
#         -P install_test.cmake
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
# The Python module (-DPYTHON=the interpreter, when built): installed with its stub into
# lib/python3/dist-packages, it loads the prefix's libmorphox and renders the CLI's frame.
if(DEFINED PYTHON)
  set(site "${prefix}/lib/python3/dist-packages")
  file(GLOB module "${site}/morphox.*.so")
  if(NOT module OR NOT EXISTS "${site}/morphox.pyi")
    message(FATAL_ERROR "cmake --install did not install the Python module and its stub in ${site}")
  endif()
  execute_process(
    COMMAND "${prefix}/bin/morphox" render "${scene}" --frames 24 --progress none
            -o "${WORK_DIR}/cli.####.exr" --set output.depth=float
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the installed morphox failed (${status}):\n${err}")
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" --unset=MORPHOX_IMAGE_MODULE
            "${PYTHON}" -c "
import morphox, sys
prefix = sys.argv[1]
assert morphox.__file__.startswith(prefix), morphox.__file__
frame = morphox.load(sys.argv[2]).prepare().render(24)
maps = [line.split()[-1] for line in open('/proc/self/maps') if 'libmorphox.so' in line]
assert maps and all(m.startswith(prefix) for m in maps), maps
morphox.write_frame(frame, sys.argv[3], depth='float')
" "${prefix}" "${scene}" "${WORK_DIR}/python.exr"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the installed Python module failed (${status}):\n${out}${err}")
  endif()
  file(SHA256 "${WORK_DIR}/cli.0024.exr" expected)
  file(SHA256 "${WORK_DIR}/python.exr" actual)
  if(NOT expected STREQUAL actual)
    message(FATAL_ERROR "the installed Python module's frame differs from the installed CLI's")
  endif()
  file(REMOVE "${WORK_DIR}/cli.0024.exr" "${WORK_DIR}/python.exr")
endif()

# The prefix stays for api_example (which builds a program against it); the frames go.
file(REMOVE_RECURSE "${WORK_DIR}/build" "${WORK_DIR}/installed")
message(STATUS "installed morphox renders the same frames as the build tree's")
