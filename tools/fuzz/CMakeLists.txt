# libFuzzer targets, one per fuzz_<name>.cpp (only with -DMORPHOX_FUZZ=ON; see run.sh).
# Each links the scene layer; fuzz_point_list also compiles the programs' point-list reader.
function(morphox_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${ARGN})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE morphox_scene morphox_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

morphox_add_fuzzer(scene)
morphox_add_fuzzer(overrides)
morphox_add_fuzzer(frame_spec)
morphox_add_fuzzer(point_list ${PROJECT_SOURCE_DIR}/tools/morphox/point_list.cpp)

add_custom_target(morphox_fuzzers)
add_dependencies(morphox_fuzzers fuzz_scene fuzz_overrides fuzz_frame_spec fuzz_point_list)
