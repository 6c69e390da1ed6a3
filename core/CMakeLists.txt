morphox_add_layer(morphox_core
  SOURCES memory_policy.cpp parallel.cpp polygon.cpp
  PRIVATE_LIBS TBB::tbb)
