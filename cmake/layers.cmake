# The library layers, lowest first: one CMake target per folder. A layer's code may include
# headers from its own folder and from the layers it names here (and, transitively, theirs);
# nothing else. morphox_add_layer() links exactly these, and check_layers.cmake fails the
# configure step and the test suite on any other include, so an upward include is an error.
#
#   morphox_layer(<target> <folder> [<lower layer targets it builds on>...])

# The public headers (include/morphox): the types every layer speaks in and the API's
# declarations, implemented by morphox_api. They include nothing but each other.
morphox_layer(morphox_public       include/morphox)
morphox_layer(morphox_core         core                 morphox_public)
morphox_layer(morphox_scene        scene                morphox_core)
morphox_layer(morphox_mesh         renderer/mesh        morphox_core)
morphox_layer(morphox_coordinates  renderer/coordinates morphox_mesh)
morphox_layer(morphox_deform       renderer/deform      morphox_coordinates)
morphox_layer(morphox_image        renderer/image       morphox_core)
morphox_layer(morphox_trace        renderer/trace       morphox_image morphox_scene)
morphox_layer(morphox_overlay      renderer/overlay     morphox_image)
morphox_layer(morphox_raster       renderer/raster      morphox_image morphox_mesh)
morphox_layer(morphox_cache        renderer/cache       morphox_deform)
morphox_layer(morphox_render       renderer/render      morphox_raster morphox_cache morphox_scene)
morphox_layer(morphox_inspect      renderer/inspect     morphox_render)
morphox_layer(morphox_preview      renderer/preview     morphox_render morphox_overlay)
# The public API (include/morphox/) over the layers: libmorphox.
morphox_layer(morphox_api          api                  morphox_inspect morphox_trace)
# The programs sit on top; they are checked like the layers.
morphox_layer(morphox              tools/morphox        morphox_api morphox_preview)
morphox_layer(morphox_make_examples tools/make_examples morphox_image)
morphox_layer(morphox_bench        tools/bench          morphox_inspect)
morphox_layer(morphox_fuzz         tools/fuzz           morphox)
