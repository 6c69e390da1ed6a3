#pragma once
// Workloads shared by the benchmarks: a 1920×1080 frame with a star cage and a non-affine pose.

#include <cmath>
#include <vector>

#include "morphox/image.h"
#include "morphox/scene.h"
#include "scene/scene_defaults.h"
#include "scene/timeline.h"

namespace morphox::bench {

constexpr double kPi = 3.14159265358979323846;

/// An n-vertex star filling a 1920 × 1080 frame (alternating radii).
inline std::vector<Vec2> full_hd_star(int n) {
  std::vector<Vec2> cage;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n, r = k % 2 ? 380.0 : 520.0;
    cage.push_back({960 + 1.6 * r * std::cos(a), 540 + 0.95 * r * std::sin(a)});
  }
  return cage;
}

/// Every vertex pushed by up to 100 px in a fixed, non-affine pattern.
inline Pose non_affine_pose(const std::vector<Vec2>& cage) {
  Pose pose = cage;
  for (std::size_t k = 0; k < pose.size(); ++k) {
    pose[k] += Vec2{100 * std::sin(1.7 * k + 0.3), 100 * std::cos(2.3 * k + 1.1)} * 0.7071;
  }
  return pose;
}

/// A smooth opaque test image (linear, premultiplied).
inline Image gradient_image(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = float(x) / width;
      p[1] = float(y) / height;
      p[2] = float((x / 16 + y / 16) % 2);
      p[3] = 1.0f;
    }
  }
  return image;
}

/// A forward mean-value scene over the whole frame with a two-key timeline (rest → pose).
inline Scene full_hd_scene(int cage_size, Exterior exterior = Exterior::deform) {
  Scene scene;
  scene.cage = full_hd_star(cage_size);
  scene.coordinates.exterior = exterior;
  scene.sampling.filter = Filter::bilinear;
  Key rest, moved;
  rest.frame = 1;
  moved.frame = 48;
  moved.pose.base = PoseSpec::Base::vertices;
  moved.pose.vertices = non_affine_pose(scene.cage);
  scene.timeline.keys = {rest, moved};
  scene.timeline.frames = default_frames(scene.timeline.keys);  // 1-48
  return scene;
}

}  // namespace morphox::bench
