morphox_add_layer(morphox_coordinates
  SOURCES green.cpp harmonic.cpp mean_value.cpp mean_value_maps.cpp
  PRIVATE_LIBS Eigen3::Eigen)
# The blocked mean value loops vectorise only when sqrt need not set errno and selects may
# evaluate both sides; no FMA contraction keeps every instruction-set copy bit-identical.
set_source_files_properties(mean_value.cpp mean_value_maps.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
