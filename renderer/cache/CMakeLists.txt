morphox_add_layer(morphox_cache SOURCES coordinate_cache.cpp)
target_compile_definitions(morphox_cache PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
