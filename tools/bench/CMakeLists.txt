add_executable(morphox_bench
  bench_main.cpp
)
target_link_libraries(morphox_bench PRIVATE morphox_renderer morphox_scene benchmark::benchmark
                      morphox_warnings)
