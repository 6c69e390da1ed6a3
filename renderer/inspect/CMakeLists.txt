morphox_add_layer(
    morphox_inspect SOURCES coordinate_fields.cpp exact_map.cpp map_error.cpp verify.cpp)
