morphox_add_layer(morphox_deform SOURCES build_coordinates.cpp coordinate_table.cpp deform_mesh.cpp
  green_map.cpp pose_basis.cpp)
