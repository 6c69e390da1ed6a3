add_executable(morphox
  morphox/check_command.cpp
  morphox/common.cpp
  morphox/coords_command.cpp
  morphox/fields_command.cpp
  morphox/main.cpp
  morphox/point_list.cpp
  morphox/poses_command.cpp
  morphox/progress.cpp
  morphox/render_command.cpp
  morphox/signals.cpp
  morphox/verify_command.cpp
)
target_include_directories(morphox PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(morphox PRIVATE MORPHOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(morphox PRIVATE morphox_renderer morphox_scene CLI11::CLI11 morphox_warnings)

add_executable(morphox_make_examples make_examples/make_examples.cpp)
target_link_libraries(morphox_make_examples PRIVATE morphox_renderer morphox_warnings)

if(MORPHOX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
