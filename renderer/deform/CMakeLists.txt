morphox_add_layer(morphox_deform SOURCES build_coordinates.cpp coordinate_table.cpp green_map.cpp
  refinement_poses.cpp)
