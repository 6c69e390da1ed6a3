# A program built on the installed library:
#   cmake -S examples/api -B build-api -DCMAKE_PREFIX_PATH=<morphox prefix> && cmake --build build-api
cmake_minimum_required(VERSION 3.25)
project(morphox_api_example LANGUAGES CXX)
find_package(morphox 0.1 CONFIG REQUIRED)
add_executable(render_frame render_frame.cpp)
target_link_libraries(render_frame PRIVATE morphox::morphox)
