morphox_add_layer(morphox_render
  SOURCES frame_passes.cpp frame_renderer.cpp motion_blur.cpp prepare.cpp sequence.cpp)
