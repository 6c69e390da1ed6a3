# One library per folder, in layer order (cmake/layers.cmake).
add_subdirectory(mesh)
add_subdirectory(coordinates)
add_subdirectory(deform)
add_subdirectory(image)
add_subdirectory(raster)
add_subdirectory(cache)
add_subdirectory(render)
add_subdirectory(inspect)
