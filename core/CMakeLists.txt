morphox_add_layer(morphox_core
  SOURCES atomic_file.cpp geometry.cpp memory_policy.cpp parallel.cpp polygon.cpp
  PRIVATE_LIBS TBB::tbb)
