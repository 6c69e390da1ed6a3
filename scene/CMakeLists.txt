morphox_add_layer(morphox_scene
  SOURCES
    arap_interpolation.cpp
    diagnostic.cpp
    easing.cpp
    frame_spec.cpp
    hermite.cpp
    pose_ops.cpp
    scene_io.cpp
    scene_validate.cpp
    timeline.cpp
  PRIVATE_LIBS yaml-cpp Eigen3::Eigen)
