# The public API (include/morphox/*.h) over the layers: a static library for the programs and
# tests built in this tree, and libmorphox.so, the installed shared library that exports it
# (only what include/morphox/ declares MORPHOX_API; everything else is hidden).
morphox_add_layer(morphox_api
  SOURCES check.cpp coordinates.cpp image_file.cpp load.cpp poses.cpp preview.cpp shot.cpp
    spelling.cpp verify.cpp)

add_library(morphox_shared SHARED version.cpp)
target_compile_definitions(morphox_shared PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(morphox_shared
  PUBLIC morphox_public
  PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,morphox_api>")
# Every layer below is linked whole as well: a public function a layer owns (trace_cage,
# sample_coordinate_fields, …) is exported whether or not the API's own units call it.
morphox_layer_closure(morphox_api morphox_api_layers)
foreach(layer IN LISTS morphox_api_layers)
  get_target_property(layer_type ${layer} TYPE)
  if(layer_type STREQUAL "STATIC_LIBRARY")
    set_property(TARGET morphox_shared PROPERTY LINK_LIBRARY_OVERRIDE_${layer} WHOLE_ARCHIVE)
  endif()
endforeach()
set_target_properties(morphox_shared PROPERTIES
  OUTPUT_NAME morphox EXPORT_NAME morphox
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  # Beside the image module in the build tree, which it finds beside itself.
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
add_dependencies(morphox_shared morphox_image_oiio)
