add_library(morphox_scene
  arap_interpolation.cpp
  diagnostic.cpp
  easing.cpp
  frame_spec.cpp
  hermite.cpp
  polygon.cpp
  pose_ops.cpp
  scene_io.cpp
  scene_validate.cpp
  timeline.cpp
)
target_include_directories(morphox_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(morphox_scene PRIVATE yaml-cpp Eigen3::Eigen morphox_warnings)
