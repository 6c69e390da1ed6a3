add_executable(morphox_bench
  bench_harmonic.cpp
  bench_filters.cpp
  bench_green.cpp
  bench_main.cpp
  bench_poses.cpp
  bench_render.cpp
  bench_sequence.cpp
)
target_include_directories(morphox_bench PRIVATE ${PROJECT_SOURCE_DIR})
# bench_sequence.cpp calls OpenImageIO directly for its reference measurement.
target_link_libraries(morphox_bench PRIVATE morphox_renderer morphox_scene benchmark::benchmark
                      OpenImageIO::OpenImageIO morphox_warnings)
# bench_harmonic.cpp runs CGAL's Harmonic_coordinates_2 (Eigen-based) as its comparison.
target_link_libraries(morphox_bench PRIVATE Eigen3::Eigen CGAL::CGAL)
