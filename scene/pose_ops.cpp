#include "scene/pose_ops.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/polygon.h"

namespace morphox {
namespace {

std::vector<int> affected_indices(const Scene& scene, const PoseOperation& op, int n) {
  if (!op.group.empty()) {
    auto it = scene.groups.find(op.group);
    if (it != scene.groups.end()) {
      std::vector<int> members;
      for (int i : it->second) {
        if (i >= 0 && i < n) members.push_back(i);
      }
      return members;
    }
  }
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

Vec2 centroid(const std::vector<Vec2>& vertices, const std::vector<int>& indices) {
  Vec2 sum{};
  for (int i : indices) sum += vertices[i];
  return indices.empty() ? sum : (1.0 / double(indices.size())) * sum;
}

// Counter-clockwise as seen on screen: with y pointing down this is the mathematically
// clockwise rotation, (x, y) → (x cos θ + y sin θ, −x sin θ + y cos θ).
Vec2 rotate_on_screen(Vec2 v, double degrees) {
  double radians = degrees * std::numbers::pi / 180.0;
  double c = std::cos(radians);
  double s = std::sin(radians);
  return {c * v.x + s * v.y, -s * v.x + c * v.y};
}

// Unit vector at `degrees` counter-clockwise on screen from +x.
Vec2 screen_direction(double degrees) {
  return rotate_on_screen({1.0, 0.0}, degrees);
}

}  // namespace

void apply_pose_operation(const Scene& scene, const PoseOperation& op,
                          std::vector<Vec2>& vertices) {
  using Kind = PoseOperation::Kind;
  const int n = int(vertices.size());
  const std::vector<int> targets = affected_indices(scene, op, n);
  const Vec2 pivot = op.pivot.value_or(centroid(vertices, targets));
  switch (op.kind) {
    case Kind::translate:
      for (int i : targets) vertices[i] += op.offset;
      break;
    case Kind::rotate:
      for (int i : targets) vertices[i] = pivot + rotate_on_screen(vertices[i] - pivot, op.degrees);
      break;
    case Kind::scale:
      for (int i : targets) {
        Vec2 d = vertices[i] - pivot;
        vertices[i] = pivot + Vec2{op.factor.x * d.x, op.factor.y * d.y};
      }
      break;
    case Kind::move:
      // With a group, only its members move (validation rejects indices outside the group).
      for (const auto& [index, offset] : op.moves) {
        if (std::find(targets.begin(), targets.end(), index) != targets.end()) {
          vertices[index] += offset;
        }
      }
      break;
    case Kind::circle:
      for (int i : targets) {
        Vec2 d = vertices[i] - op.center;
        double len = length(d);
        Vec2 dir = len > 0.0 ? (1.0 / len) * d : Vec2{1.0, 0.0};
        vertices[i] = op.center + op.radius * dir;
      }
      break;
    case Kind::regular: {
      std::vector<Vec2> current;
      for (int i : targets) current.push_back(vertices[i]);
      // signed_area > 0 in y-down coordinates looks clockwise on screen: step the angle the
      // other way so the regular polygon turns the same way round as the vertices did.
      const double turn = signed_area(current) > 0.0 ? -1.0 : 1.0;
      const int m = int(targets.size());
      for (int k = 0; k < m; ++k) {
        double angle = op.degrees + turn * 360.0 * k / m;
        vertices[targets[k]] = op.center + op.radius * screen_direction(angle);
      }
      break;
    }
  }
}

}  // namespace morphox
