# The library the executables link: image_io.h without OpenImageIO. PNG and EXR are read and
# written with libpng and OpenEXR directly (direct_io.cpp: a few light libraries, ≈ 7 ms of
# start-up); image_module.cpp loads the OIIO module for everything else on first use.
find_package(PNG 1.6 REQUIRED)
set(MORPHOX_IMAGE_SHARED_SOURCES display_encoding.cpp frame_file.cpp gif_timing.cpp
                                   transfer_function.cpp)
# Layered files (layered_image.cpp): OpenRaster's zip and stack.xml through libzip and pugixml,
# PSD layer records read directly.
morphox_add_layer(morphox_image
  SOURCES colour_map.cpp direct_io.cpp exr_file.cpp image_header.cpp image_limits.cpp
          image_module.cpp layered_image.cpp ora_file.cpp png_file.cpp psd_file.cpp
          ${MORPHOX_IMAGE_SHARED_SOURCES}
  PRIVATE_LIBS ${CMAKE_DL_LIBS} PNG::PNG OpenEXR::OpenEXR PkgConfig::LIBZIP pugixml::pugixml)
target_compile_definitions(morphox_image PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
# Relative to the installed executable's folder's parent (install rules: CMakeLists.txt).
set(MORPHOX_IMAGE_MODULE_INSTALL_DIR "lib/morphox" CACHE INTERNAL "")
target_compile_definitions(morphox_image
  PRIVATE MORPHOX_IMAGE_MODULE_INSTALL_DIR="${MORPHOX_IMAGE_MODULE_INSTALL_DIR}")

# The module with everything that calls OpenImageIO (image_io.cpp), written beside the morphox
# executable (build/tools/) so that the build tree runs as it is. It links its own copy of the
# few core/scene functions it uses, so those static libraries are built position-independent.
add_library(morphox_image_oiio MODULE image_io.cpp ${MORPHOX_IMAGE_SHARED_SOURCES})
target_include_directories(morphox_image_oiio PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(morphox_image_oiio PRIVATE morphox_core
                      OpenImageIO::OpenImageIO OpenEXR::OpenEXR morphox_warnings)
target_compile_definitions(morphox_image_oiio PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
set_target_properties(morphox_image_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Export only the table, not the core/scene functions linked in.
target_link_options(morphox_image_oiio PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(morphox_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Makes `target` (an executable outside build/tools, e.g. the tests) find the module beside
# itself: a copy refreshed whenever the module is rebuilt.
function(morphox_image_module_beside target)
  get_target_property(dir ${target} BINARY_DIR)
  set(copy ${dir}/libmorphox_image_oiio.so)
  add_custom_command(OUTPUT ${copy}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:morphox_image_oiio> ${copy}
    DEPENDS morphox_image_oiio $<TARGET_FILE:morphox_image_oiio>
    COMMENT "Copying the image module beside ${target}")
  add_custom_target(${target}_image_module DEPENDS ${copy})
  add_dependencies(${target} ${target}_image_module)
endfunction()
