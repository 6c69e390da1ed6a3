#include "scene/scene_validate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/polygon.h"
#include "morphox/load.h"
#include "scene/enum_names.h"
#include "scene/scene_io.h"
#include "scene/timeline.h"

namespace morphox {
namespace {

std::string point_text(Vec2 p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

class Checker {
 public:
  Checker(const Scene& scene, const UnparsedPaths& unparsed) : scene_(scene), unparsed_(unparsed) {}

  bool parsed(const std::string& path) const { return !unparsed_.contains(path); }

  void error(const std::string& path, std::string message) {
    errors_.push_back({scene_.file, location_of(scene_, path), std::move(message), path});
  }

  /// Nothing reported and nothing unparsed: the scene is complete and consistent so far.
  bool clean() const { return errors_.empty() && unparsed_.empty(); }

  std::vector<Diagnostic> take() { return std::move(errors_); }

 private:
  const Scene& scene_;
  const UnparsedPaths& unparsed_;
  std::vector<Diagnostic> errors_;
};

void check_cage(const Scene& scene, Checker& c) {
  const auto defect = find_polygon_defect(scene.cage);
  if (!defect) return;
  const auto [i, j] = defect->indices;
  switch (defect->kind) {
    case PolygonDefect::Kind::too_few_vertices:
      c.error("cage", "cage: needs at least 3 vertices, got " + std::to_string(scene.cage.size()));
      break;
    case PolygonDefect::Kind::repeated_vertex:
      c.error("cage", "cage: is not a simple polygon: vertices " + std::to_string(i) + " and " +
                          std::to_string(j) + " are both at " + point_text(scene.cage[i]));
      break;
    case PolygonDefect::Kind::edges_touch: {
      const int n = int(scene.cage.size());
      auto edge = [&](int e) {
        return std::to_string(e) + " (vertex " + std::to_string(e) + " → " +
               std::to_string((e + 1) % n) + ")";
      };
      c.error("cage", "cage: is not a simple polygon: edges " + edge(i) + " and " + edge(j) +
                          " cross, touch or overlap");
      break;
    }
    case PolygonDefect::Kind::zero_area:
      c.error("cage", "cage: encloses no area (all vertices on one line)");
      break;
  }
}

void check_groups(const Scene& scene, Checker& c, bool cage_ok) {
  if (!cage_ok) return;
  const int n = int(scene.cage.size());
  for (const auto& [name, members] : scene.groups) {
    const std::string path = "groups." + name;
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i] < 0 || members[i] >= n) {
        c.error(path + "[" + std::to_string(i) + "]",
                path + ": vertex " + std::to_string(members[i]) + " does not exist (the cage has " +
                    std::to_string(n) + " vertices, 0 to " + std::to_string(n - 1) + ")");
      }
    }
  }
}

void check_open_edges(const Scene& scene, Checker& c, bool cage_ok) {
  if (!cage_ok) return;
  const int n = int(scene.cage.size());
  const auto& edges = scene.coordinates.green.open_edges;
  const std::string path = "coordinates.green.open_edges";
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    if (edges[i] < 0 || edges[i] >= n) {
      c.error(item, path + ": edge " + std::to_string(edges[i]) + " does not exist (the cage has " +
                        std::to_string(n) + " edges, 0 to " + std::to_string(n - 1) + ")");
    } else if (std::find(edges.begin(), edges.begin() + i, edges[i]) != edges.begin() + i) {
      c.error(item, path + ": edge " + std::to_string(edges[i]) + " is listed twice");
    }
  }
}

// Harmonic coordinates exist only inside the cage (Dirichlet problem on its interior).
void check_exterior(const Scene& scene, Checker& c) {
  if (scene.coordinates.method == CoordinateMethod::harmonic &&
      scene.coordinates.exterior == Exterior::deform) {
    c.error("coordinates.exterior",
            "coordinates.exterior: 'deform' is not available for harmonic coordinates (they are "
            "defined inside the cage only); use 'clear'");
  }
}

void check_pose(const Scene& scene, Checker& c, bool cage_ok, std::size_t k) {
  const Key& key = scene.timeline.keys[k];
  const PoseSpec& pose = key.pose;
  const std::string path = "timeline.keys[" + std::to_string(k) + "].pose";
  if (!c.parsed(path)) return;
  const int n = int(scene.cage.size());
  if (pose.base == PoseSpec::Base::vertices && cage_ok && int(pose.vertices.size()) != n) {
    c.error(path, path + ": has " + std::to_string(pose.vertices.size()) +
                      " vertices, but the cage has " + std::to_string(n));
  }
  if (pose.base == PoseSpec::Base::previous && k == 0) {
    c.error(path + ".from",
            path + ": 'previous' on the first key has no previous pose to start from");
  }
  if (pose.base == PoseSpec::Base::key) {
    bool found = false;
    for (std::size_t j = 0; j < k; ++j)
      found |= scene.timeline.keys[j].frame == pose.base_key_frame;
    if (!found) {
      c.error(path + ".from",
              path + ": 'key " + std::to_string(pose.base_key_frame) +
                  "' names no earlier key (keys can only start from keys before them)");
    }
  }
  for (const PoseOperation& op : pose.operations) {
    const std::string op_path = path + "." + std::string(enum_name(op.kind));
    if (!op.group.empty() && !scene.groups.contains(op.group)) {
      c.error(op_path + ".group",
              op_path + ": group '" + op.group + "' is not defined in 'groups'");
    }
    if (op.kind != PoseOperation::Kind::move || !cage_ok) continue;
    const auto group = scene.groups.find(op.group);
    for (const auto& [index, offset] : op.moves) {
      if (index < 0 || index >= n) {
        c.error(op_path + "." + std::to_string(index),
                op_path + ": vertex " + std::to_string(index) + " does not exist (the cage has " +
                    std::to_string(n) + " vertices, 0 to " + std::to_string(n - 1) + ")");
      } else if (!op.group.empty() && group != scene.groups.end() &&
                 std::find(group->second.begin(), group->second.end(), index) ==
                     group->second.end()) {
        c.error(
            op_path + "." + std::to_string(index),
            op_path + ": vertex " + std::to_string(index) + " is not in group '" + op.group + "'");
      }
    }
  }
}

void check_key_order(const Scene& scene, Checker& c) {
  const auto& keys = scene.timeline.keys;
  auto frame_path = [](std::size_t k) { return "timeline.keys[" + std::to_string(k) + "].frame"; };
  // Compare each key with the last well-formed one before it.
  std::optional<std::size_t> previous;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!c.parsed(frame_path(k)) || !c.parsed("timeline.keys[" + std::to_string(k) + "]")) {
      continue;
    }
    if (previous && keys[k].frame <= keys[*previous].frame) {
      c.error(frame_path(k), frame_path(k) + ": key frames must increase strictly, but frame " +
                                 std::to_string(keys[k].frame) + " follows frame " +
                                 std::to_string(keys[*previous].frame));
    }
    previous = k;
  }
}

// Every number is within ±kMaxCoordinate, but operations can carry a key's pose beyond it
// (scale by 1000 of a 2000 px cage); such a pose would reach the renderer only as an overflow.
void check_key_pose_range(const Scene& scene, Checker& c) {
  const std::vector<Pose> poses = resolve_key_poses(scene);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (std::size_t v = 0; v < poses[k].size(); ++v) {
      const Vec2 p = poses[k][v];
      if (std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate) continue;
      const std::string path = "timeline.keys[" + std::to_string(k) + "].pose";
      c.error(path, path + ": moves cage vertex " + std::to_string(v) + " to " + point_text(p) +
                        ", out of range (a pose must stay within ±" +
                        std::to_string(int(kMaxCoordinate)) + " px)");
      break;
    }
  }
}

}  // namespace

// Green coordinates: the map beyond the cage exists only through open edges (partial cages),
// and the forward mesh is the only mapping (the Green map has no closed-form inverse).
void check_green(const Scene& scene, Checker& c) {
  if (scene.coordinates.method != CoordinateMethod::green) return;
  if (scene.coordinates.exterior == Exterior::deform) {
    c.error("coordinates.exterior",
            "coordinates.exterior: 'deform' is not available for green coordinates (outside the "
            "cage they are zero, or continue only through coordinates.green.open_edges); use "
            "'clear'");
  }
  if (scene.coordinates.mapping == Mapping::inverse) {
    c.error("coordinates.mapping",
            "coordinates.mapping: 'inverse' is not available for green coordinates; use 'forward'");
  }
}

// Data passes come from the forward mesh (the triangle that owns each pixel); the inverse
// mapping has no mesh to take them from.
void check_passes(const Scene& scene, Checker& c) {
  if (scene.coordinates.mapping != Mapping::inverse) return;
  for (std::size_t i = 0; i < scene.output.passes.size(); ++i) {
    const Pass p = scene.output.passes[i];
    if (p == Pass::rgba) continue;
    c.error("output.passes[" + std::to_string(i) + "]",
            "output.passes: pass '" + std::string(enum_name(p)) +
                "' needs coordinates.mapping: forward (the inverse mapping has no mesh to take "
                "it from)");
  }
}

// An explicit pose of a traced cage needs the count fixed by `cage.trace.vertices`.
void check_traced_pose_counts(const Scene& scene, Checker& c) {
  const std::optional<int> n = scene.cage_trace->vertices;
  for (std::size_t k = 0; k < scene.timeline.keys.size(); ++k) {
    const PoseSpec& pose = scene.timeline.keys[k].pose;
    if (pose.base != PoseSpec::Base::vertices) continue;
    const std::string path = "timeline.keys[" + std::to_string(k) + "].pose";
    const std::string count = std::to_string(pose.vertices.size());
    if (!n) {
      c.error(path, path + ": lists " + count +
                        " vertices, but the traced cage's count is not fixed; set "
                        "cage.trace.vertices: " +
                        count);
    } else if (int(pose.vertices.size()) != *n) {
      c.error(path, path + ": lists " + count + " vertices, but cage.trace.vertices is " +
                        std::to_string(*n));
    }
  }
}

std::vector<Diagnostic> validate_scene(const Scene& scene, const UnparsedPaths& unparsed) {
  Checker c(scene, unparsed);
  // A traced cage is not known before the image is read: its checks wait for it
  // (renderer/trace/traced_scene.h validates again), except explicit poses' counts.
  const bool cage_pending = scene.cage_trace && scene.cage.empty();
  if (cage_pending) check_traced_pose_counts(scene, c);
  const bool cage_ok = c.parsed("cage") && !cage_pending;
  if (cage_ok) check_cage(scene, c);
  check_groups(scene, c, cage_ok);
  check_open_edges(scene, c, cage_ok);
  check_exterior(scene, c);
  for (std::size_t k = 0; k < scene.timeline.keys.size(); ++k) check_pose(scene, c, cage_ok, k);
  check_key_order(scene, c);
  check_green(scene, c);
  check_passes(scene, c);
  // Resolving poses needs consistent keys, groups and vertex counts.
  if (c.clean()) check_key_pose_range(scene, c);
  return c.take();
}

std::vector<Diagnostic> validate_scene(const Scene& scene) {
  return validate_scene(scene, {});
}

}  // namespace morphox
