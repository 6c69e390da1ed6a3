# The public headers (include/morphox/): every layer and every program built on the library
# includes them as "morphox/…" / <morphox/…>.
add_library(morphox_public INTERFACE)
target_include_directories(morphox_public INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(morphox_public INTERFACE cxx_std_20)
