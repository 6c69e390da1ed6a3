morphox_add_layer(morphox_core
  SOURCES geometry.cpp memory_policy.cpp parallel.cpp polygon.cpp
  PRIVATE_LIBS TBB::tbb)
