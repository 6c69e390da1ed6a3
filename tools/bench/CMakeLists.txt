# bench_sequence.cpp and bench_threads.cpp call OpenImageIO directly for their reference
# measurements;
# bench_harmonic.cpp runs CGAL's Harmonic_coordinates_2 (Eigen-based) as its comparison.
morphox_add_layer(morphox_bench PROGRAM
  SOURCES
    bench_harmonic.cpp
    bench_filters.cpp
    bench_encoding.cpp
    bench_green.cpp
    bench_main.cpp
    bench_passes.cpp
    bench_poses.cpp
    bench_render.cpp
    bench_scale.cpp
    bench_sequence.cpp
    bench_shot.cpp
    bench_threads.cpp
    bench_trace.cpp
  PRIVATE_LIBS benchmark::benchmark OpenImageIO::OpenImageIO Eigen3::Eigen CGAL::CGAL)
morphox_image_module_beside(morphox_bench)

# CGAL's harmonic coordinates as a whole process, timed against `morphox coords` (no morphox
# code: a plain program on CGAL and Eigen).
add_executable(cgal_harmonic_points cgal_harmonic_points.cpp)
target_link_libraries(cgal_harmonic_points PRIVATE CGAL::CGAL Eigen3::Eigen)
