add_executable(morphox
  morphox/main.cpp
)
target_link_libraries(morphox PRIVATE morphox_renderer morphox_scene CLI11::CLI11 morphox_warnings)

add_executable(morphox_make_examples make_examples/make_examples.cpp)
target_link_libraries(morphox_make_examples PRIVATE morphox_renderer morphox_warnings)

if(MORPHOX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
