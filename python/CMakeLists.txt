# The `morphox` Python module (docs/python.md), built on the public API alone (libmorphox.so and
# include/morphox/) with Debian's pybind11 for Debian's interpreter, into build/python/:
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import morphox'
# and installed by `cmake --install` into lib/python3/dist-packages under the prefix, where
# Debian's python3 finds it for /usr and /usr/local (its stub file morphox.pyi beside it).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation (it only lengthens the link; the work is in libmorphox).
pybind11_add_module(morphox_python MODULE NO_EXTRAS conversions.cpp morphox_module.cpp)
set_target_properties(morphox_python PROPERTIES
  OUTPUT_NAME morphox
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  # libmorphox.so.0: build/tools in the build tree (CMake's build RPATH), <prefix>/<libdir>
  # once installed (from <prefix>/lib/python3/dist-packages).
  INSTALL_RPATH "$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")
target_include_directories(morphox_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(morphox_python PRIVATE morphox_shared morphox_warnings)
# The stub beside the module, in the build tree as once installed.
add_custom_command(TARGET morphox_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/morphox.pyi
          ${CMAKE_CURRENT_BINARY_DIR}/morphox.pyi)

set(MORPHOX_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python module, under the prefix")
install(TARGETS morphox_python LIBRARY DESTINATION ${MORPHOX_PYTHON_INSTALL_DIR})
install(FILES morphox.pyi DESTINATION ${MORPHOX_PYTHON_INSTALL_DIR})
