# Drawing over images for people to look at: checkerboards, lines, dots, labels, resizing.
morphox_add_layer(morphox_overlay SOURCES overlay.cpp)
