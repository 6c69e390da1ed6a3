# libFuzzer targets, one per fuzz_<name>.cpp (only with -DMORPHOX_FUZZ=ON; see run.sh), and
# fuzz_seeds, which writes the seeds of the targets that read files.
# fuzz_point_list also compiles the programs' point-list reader; the cache targets and
# fuzz_seeds share the keys of fuzz_inputs.cpp.
find_package(ZLIB REQUIRED)  # the PNG CRCs of fuzz_png, the handmade PNGs of fuzz_seeds

function(morphox_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(fuzz_${name} fuzz_${name}.cpp ${arg_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE morphox_scene ${arg_LIBS} morphox_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

morphox_add_fuzzer(scene)
morphox_add_fuzzer(overrides)
morphox_add_fuzzer(frame_spec)
morphox_add_fuzzer(point_list SOURCES ${PROJECT_SOURCE_DIR}/tools/morphox/point_list.cpp)
morphox_add_fuzzer(image_header LIBS morphox_image)
morphox_add_fuzzer(png LIBS morphox_image OpenEXR::OpenEXR ZLIB::ZLIB)
morphox_add_fuzzer(exr LIBS morphox_image OpenEXR::OpenEXR)
morphox_add_fuzzer(coordinate_cache SOURCES fuzz_inputs.cpp LIBS morphox_render morphox_trace)
morphox_add_fuzzer(trace_cache SOURCES fuzz_inputs.cpp LIBS morphox_render morphox_trace)

add_executable(fuzz_seeds fuzz_seeds.cpp fuzz_inputs.cpp)
target_include_directories(fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_seeds PRIVATE morphox_render morphox_trace OpenEXR::OpenEXR ZLIB::ZLIB
                      morphox_warnings)

add_custom_target(morphox_fuzzers)
add_dependencies(morphox_fuzzers fuzz_scene fuzz_overrides fuzz_frame_spec fuzz_point_list
                 fuzz_image_header fuzz_png fuzz_exr fuzz_coordinate_cache fuzz_trace_cache
                 fuzz_seeds)
