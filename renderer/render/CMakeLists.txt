morphox_add_layer(morphox_render
  SOURCES band_drawing.cpp coverage.cpp deformed_mesh.cpp draw_band_adaptive.cpp
    draw_band_bicubic.cpp draw_band_bilinear.cpp draw_band_ewa.cpp draw_band_nearest.cpp
    draw_mesh.cpp frame_passes.cpp frame_renderer.cpp inverse_render.cpp memory_estimate.cpp
    mesh_passes.cpp motion_blur.cpp preflight.cpp prepare.cpp refinement_poses.cpp render_pose.cpp
    render_settings.cpp sequence.cpp canvas_fit.cpp layer_placement.cpp layered_shot.cpp shot_frame.cpp)
