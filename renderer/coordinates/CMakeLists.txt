morphox_add_layer(morphox_coordinates
  SOURCES green.cpp green_raw.cpp harmonic.cpp mean_value.cpp mean_value_maps.cpp vector_math.cpp
  PRIVATE_LIBS Eigen3::Eigen Sleef::sleef)
# The blocked mean value and Green loops vectorise only when sqrt need not set errno and selects
# may evaluate both sides; no FMA contraction keeps every instruction-set copy bit-identical
# (and, for Green, equal to the edge-by-edge form).
set_source_files_properties(mean_value.cpp mean_value_maps.cpp green.cpp green_raw.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
# sleef.h declares its 4-wide functions only for AVX builds; the file runs only on AVX CPUs.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(morphox_coordinates PRIVATE vector_math_avx.cpp)
  set_source_files_properties(vector_math_avx.cpp PROPERTIES COMPILE_OPTIONS "-mavx")
endif()
