morphox_add_layer(morphox_render
  SOURCES coverage.cpp draw_mesh.cpp forward_render.cpp frame_passes.cpp frame_renderer.cpp
    inverse_render.cpp memory_estimate.cpp motion_blur.cpp prepare.cpp render_pose.cpp render_scene.cpp
    render_settings.cpp sequence.cpp)
