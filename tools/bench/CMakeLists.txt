# bench_sequence.cpp calls OpenImageIO directly for its reference measurement;
# bench_harmonic.cpp runs CGAL's Harmonic_coordinates_2 (Eigen-based) as its comparison.
morphox_add_layer(morphox_bench PROGRAM
  SOURCES
    bench_harmonic.cpp
    bench_filters.cpp
    bench_encoding.cpp
    bench_green.cpp
    bench_main.cpp
    bench_poses.cpp
    bench_render.cpp
    bench_sequence.cpp
  PRIVATE_LIBS benchmark::benchmark OpenImageIO::OpenImageIO Eigen3::Eigen CGAL::CGAL)
