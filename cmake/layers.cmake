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
morphox_layer(morphox_composite    renderer/composite   morphox_core)
morphox_layer(morphox_raster       renderer/raster      morphox_image morphox_mesh)
morphox_layer(morphox_cache        renderer/cache       morphox_deform)
morphox_layer(morphox_render       renderer/render      morphox_raster morphox_cache morphox_scene morphox_composite)
morphox_layer(morphox_inspect      renderer/inspect     morphox_render)
morphox_layer(morphox_preview      renderer/preview     morphox_render morphox_overlay)
# The public API (include/morphox/) over the layers: libmorphox.
morphox_layer(morphox_api          api                  morphox_inspect morphox_trace morphox_preview)
# The programs sit on top; they are checked like the layers. The morphox program includes only
# the public headers (it is linked to libmorphox.so).
morphox_layer(morphox              tools/morphox        morphox_public)
morphox_layer(morphox_make_examples tools/make_examples morphox_image)
# The Python module, like the program, is built on libmorphox and the public headers alone.
morphox_layer(morphox_python       python               morphox_public)
morphox_layer(morphox_bench        tools/bench          morphox_inspect morphox_trace)
# The fuzz targets; their seed writer also makes the tests' handmade PNGs
# (tests/renderer/image/handmade_png.h).
morphox_layer(morphox_fuzz         tools/fuzz           morphox morphox_scene morphox_render morphox_trace
                                                        morphox_tests_image)

# The tests mirror the layers: the tests of a folder build on the layer they test (and the
# support header tests/test_support.h), so a test needs nothing above what it tests. A test
# that exercises several layers lives with the highest of them. tests/CMakeLists.txt builds
# one object library per folder, linked to exactly these.
morphox_layer(morphox_test_support     tests                      morphox_public)
morphox_layer(morphox_tests_core       tests/core                 morphox_core morphox_test_support)
morphox_layer(morphox_tests_scene      tests/scene                morphox_scene morphox_test_support)
# The mesh is checked against the coordinates it is built to interpolate.
morphox_layer(morphox_tests_mesh       tests/renderer/mesh        morphox_mesh morphox_coordinates morphox_test_support)
morphox_layer(morphox_tests_coordinates tests/renderer/coordinates morphox_coordinates morphox_test_support)
# Deformation, the coordinate cache and traced scenes are checked on scenes prepared as the
# renderer prepares them.
morphox_layer(morphox_tests_deform     tests/renderer/deform      morphox_deform morphox_render morphox_test_support)
morphox_layer(morphox_tests_image      tests/renderer/image       morphox_image morphox_test_support)
morphox_layer(morphox_tests_trace      tests/renderer/trace       morphox_trace morphox_render morphox_test_support)
morphox_layer(morphox_tests_overlay    tests/renderer/overlay     morphox_overlay morphox_test_support)
morphox_layer(morphox_tests_composite  tests/renderer/composite   morphox_composite morphox_test_support)
morphox_layer(morphox_tests_raster     tests/renderer/raster      morphox_raster morphox_test_support)
morphox_layer(morphox_tests_cache      tests/renderer/cache       morphox_cache morphox_render morphox_test_support)
morphox_layer(morphox_tests_render     tests/renderer/render      morphox_render morphox_tests_scene morphox_tests_coordinates)
morphox_layer(morphox_tests_inspect    tests/renderer/inspect     morphox_inspect morphox_tests_render)
morphox_layer(morphox_tests_preview    tests/renderer/preview     morphox_preview morphox_tests_render)
# The API's tests see the public headers (they link morphox_api) and, as the reference for
# the key poses, the scene's own resolution of them.
morphox_layer(morphox_tests_api        tests/api                  morphox_public morphox_scene morphox_test_support)
# The program's tests run it and read what it wrote.
morphox_layer(morphox_tests_tools      tests/tools                morphox_api morphox_preview morphox_tests_trace morphox_tests_scene)
morphox_layer(morphox_tests_faults     tests/faults               morphox_tests_tools morphox_tests_image)
