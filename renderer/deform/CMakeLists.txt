morphox_add_layer(morphox_deform SOURCES coordinate_table.cpp green_map.cpp)
