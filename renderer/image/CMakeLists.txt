morphox_add_layer(morphox_image
  SOURCES colour_map.cpp image_io.cpp
  PRIVATE_LIBS OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
target_compile_definitions(morphox_image PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
