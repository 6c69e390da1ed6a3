morphox_add_layer(morphox_coordinates
  SOURCES green.cpp harmonic.cpp mean_value.cpp
  PRIVATE_LIBS Eigen3::Eigen)
