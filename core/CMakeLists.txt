morphox_add_layer(morphox_core
  SOURCES atomic_file.cpp cache_file.cpp geometry.cpp memory_policy.cpp ordered_sum.cpp
          output_format.cpp output_target.cpp parallel.cpp polygon.cpp temp_registry.cpp
  PRIVATE_LIBS TBB::tbb)
# Same bits from every instruction-set copy: no FMA contraction (core/ordered_sum.h).
set_source_files_properties(ordered_sum.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
