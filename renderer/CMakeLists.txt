add_library(morphox_renderer
  coordinates/green.cpp
  coordinates/harmonic.cpp
  coordinates/mean_value.cpp
  deform/coordinate_table.cpp
  deform/green_map.cpp
  image/colour_map.cpp
  image/image_io.cpp
  mesh/mesh_seeding.cpp
  mesh/rest_mesh.cpp
  mesh/size_field.cpp
  mesh/triangle_locator.cpp
  raster/coverage_cells.cpp
  raster/ewa.cpp
  raster/mip_pyramid.cpp
  raster/rasterizer.cpp
  raster/sampling.cpp
  render/coordinate_cache.cpp
  render/coordinate_fields.cpp
  render/frame_passes.cpp
  render/frame_renderer.cpp
  render/map_error.cpp
  render/memory_policy.cpp
  render/mesh_snapping.cpp
  render/motion_blur.cpp
  render/parallel.cpp
  render/prepare.cpp
  render/sequence.cpp
  render/silhouette.cpp
)
target_include_directories(morphox_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(morphox_renderer PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(morphox_renderer
  PUBLIC morphox_scene
  PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR TBB::tbb Eigen3::Eigen CGAL::CGAL
          morphox_warnings)
