# Tracing cages from an image's alpha (trace_cage.h) and `cage: {trace: …}` scenes.
morphox_add_layer(morphox_trace
  SOURCES cage_polish.cpp cage_regions.cpp cell_grid.cpp run_dilation.cpp run_grid.cpp
          trace_cache.cpp trace_cage.cpp traced_scene.cpp
  PRIVATE_LIBS CGAL::CGAL)
target_compile_definitions(morphox_trace PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
