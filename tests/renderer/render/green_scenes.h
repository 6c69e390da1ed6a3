#pragma once
// The Green scenes the render and inspect tests share: a non-convex arrow cage with room
// beyond two of its edges, and a smooth pose of it.

#include <cmath>
#include <utility>
#include <vector>

#include "tests/test_support.h"

namespace morphox::testing {

// A non-convex 8-vertex cage inside a 96 × 72 image; edge 1 ((44, 8) → (84, 16)) and edge 3
// ((72, 38) → (86, 62)) face the image border with room beyond them.
inline std::vector<Vec2> green_arrow_cage() {
  return {{10, 12}, {44, 8}, {84, 16}, {72, 38}, {86, 62}, {48, 54}, {30, 64}, {14, 44}};
}

// A Green scene of green_arrow_cage() continued through `open_edges`.
inline Scene green_scene(std::vector<int> open_edges, Filter filter = Filter::bilinear) {
  Scene scene = make_scene(green_arrow_cage(), Exterior::clear, filter);
  scene.coordinates.method = CoordinateMethod::green;
  scene.coordinates.green.open_edges = std::move(open_edges);
  return scene;
}

// A smooth non-affine pose of the arrow cage (every vertex moved up to ~5 px).
inline Pose wavy_pose() {
  Pose pose = green_arrow_cage();
  for (std::size_t k = 0; k < pose.size(); ++k) {
    pose[k] += Vec2{5 * std::sin(1.7 * k + 0.3), 4 * std::cos(2.3 * k + 1.1)};
  }
  return pose;
}

}  // namespace morphox::testing
