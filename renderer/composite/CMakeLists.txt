# Putting layers together: Cryptomatte ID mattes.
morphox_add_layer(morphox_composite SOURCES cryptomatte.cpp)
