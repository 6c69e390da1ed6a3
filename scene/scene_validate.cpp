#include "scene/scene_validate.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/polygon.h"
#include "morphox/load.h"
#include "scene/enum_names.h"
#include "scene/layers.h"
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

  /// Errors so far (for checks that need the ones before them to have passed).
  std::size_t error_count() const { return errors_.size(); }

 private:
  const Scene& scene_;
  const UnparsedPaths& unparsed_;
  std::vector<Diagnostic> errors_;
};

// The image part of a scene: the scene itself (a single-image scene), or one of its layers as
// layer_scene gives it. Its fields are read from `scene`; messages and locations name them by
// their path in the file (`cage` or `layers[2].cage`, `timeline.keys` or `layers[2].keys`).
struct Part {
  const Scene& scene;
  std::string prefix;  // "" or "layers[2]."
  std::string keys;    // "timeline.keys" or "layers[2].keys"
  std::string path(std::string_view field) const { return prefix + std::string(field); }
  std::string key(std::size_t k) const { return keys + "[" + std::to_string(k) + "]"; }
};

void check_cage(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  const std::string cage = part.path("cage");
  const auto defect = find_polygon_defect(scene.cage);
  if (!defect) return;
  const auto [i, j] = defect->indices;
  switch (defect->kind) {
    case PolygonDefect::Kind::too_few_vertices:
      c.error(cage, cage + ": needs at least 3 vertices, got " + std::to_string(scene.cage.size()));
      break;
    case PolygonDefect::Kind::repeated_vertex:
      c.error(cage, cage + ": is not a simple polygon: vertices " + std::to_string(i) + " and " +
                        std::to_string(j) + " are both at " + point_text(scene.cage[i]));
      break;
    case PolygonDefect::Kind::edges_touch: {
      const int n = int(scene.cage.size());
      auto edge = [&](int e) {
        return std::to_string(e) + " (vertex " + std::to_string(e) + " → " +
               std::to_string((e + 1) % n) + ")";
      };
      c.error(cage, cage + ": is not a simple polygon: edges " + edge(i) + " and " + edge(j) +
                        " cross, touch or overlap");
      break;
    }
    case PolygonDefect::Kind::zero_area:
      c.error(cage, cage + ": encloses no area (all vertices on one line)");
      break;
  }
}

void check_groups(const Part& part, Checker& c, bool cage_ok) {
  if (!cage_ok) return;
  const Scene& scene = part.scene;
  const int n = int(scene.cage.size());
  for (const auto& [name, members] : scene.groups) {
    const std::string path = part.path("groups." + name);
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (members[i] < 0 || members[i] >= n) {
        c.error(path + "[" + std::to_string(i) + "]",
                path + ": vertex " + std::to_string(members[i]) + " does not exist (the cage has " +
                    std::to_string(n) + " vertices, 0 to " + std::to_string(n - 1) + ")");
      }
    }
  }
}

void check_open_edges(const Part& part, Checker& c, bool cage_ok) {
  if (!cage_ok) return;
  const Scene& scene = part.scene;
  const int n = int(scene.cage.size());
  const auto& edges = scene.coordinates.green.open_edges;
  const std::string path = part.path("coordinates.green.open_edges");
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
void check_exterior(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  if (scene.coordinates.method == CoordinateMethod::harmonic &&
      scene.coordinates.exterior == Exterior::deform) {
    const std::string path = part.path("coordinates.exterior");
    c.error(path, path +
                      ": 'deform' is not available for harmonic coordinates (they are "
                      "defined inside the cage only); use 'clear'");
  }
}

void check_pose(const Part& part, Checker& c, bool cage_ok, std::size_t k) {
  const Scene& scene = part.scene;
  const Key& key = scene.timeline.keys[k];
  const PoseSpec& pose = key.pose;
  const std::string path = part.key(k) + ".pose";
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
      c.error(op_path + ".group", op_path + ": group '" + op.group + "' is not defined in '" +
                                      part.path("groups") + "'");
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

// Key frames of any list (pose keys, keyed values, order keys) at `keys_path` must increase.
template <typename K>
void check_frames_increase(const std::vector<K>& keys, const std::string& keys_path, Checker& c) {
  auto key_path = [&](std::size_t k) { return keys_path + "[" + std::to_string(k) + "]"; };
  // Compare each key with the last well-formed one before it.
  std::optional<std::size_t> previous;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string frame_path = key_path(k) + ".frame";
    if (!c.parsed(frame_path) || !c.parsed(key_path(k))) continue;
    if (previous && keys[k].frame <= keys[*previous].frame) {
      c.error(frame_path, frame_path + ": key frames must increase strictly, but frame " +
                              std::to_string(keys[k].frame) + " follows frame " +
                              std::to_string(keys[*previous].frame));
    }
    previous = k;
  }
}

// Every number is within ±kMaxCoordinate, but operations can carry a key's pose beyond it
// (scale by 1000 of a 2000 px cage); such a pose would reach the renderer only as an overflow.
void check_key_pose_range(const Part& part, Checker& c) {
  const std::vector<Pose> poses = resolve_key_poses(part.scene);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (std::size_t v = 0; v < poses[k].size(); ++v) {
      const Vec2 p = poses[k][v];
      if (std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate) continue;
      const std::string path = part.key(k) + ".pose";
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
void check_green(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  if (scene.coordinates.method != CoordinateMethod::green) return;
  if (scene.coordinates.exterior == Exterior::deform) {
    const std::string path = part.path("coordinates.exterior");
    c.error(path, path +
                      ": 'deform' is not available for green coordinates (outside the "
                      "cage they are zero, or continue only through " +
                      part.path("coordinates.green.open_edges") + "); use 'clear'");
  }
  if (scene.coordinates.mapping == Mapping::inverse) {
    const std::string path = part.path("coordinates.mapping");
    c.error(path, path + ": 'inverse' is not available for green coordinates; use 'forward'");
  }
}

// Data passes come from the forward mesh (the triangle that owns each pixel); the inverse
// mapping has no mesh to take them from.
void check_passes(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  if (scene.coordinates.mapping != Mapping::inverse) return;
  for (std::size_t i = 0; i < scene.output.passes.size(); ++i) {
    const Pass p = scene.output.passes[i];
    if (p == Pass::rgba || p == Pass::layers || p == Pass::cryptomatte) continue;
    c.error("output.passes[" + std::to_string(i) + "]",
            "output.passes: pass '" + std::string(enum_name(p)) + "' needs " +
                part.path("coordinates.mapping") +
                ": forward (the inverse mapping has no mesh to take it from)");
  }
}

// `layers` and `cryptomatte` name a shot's layers: a single-image scene has none.
void check_shot_passes(const Scene& scene, Checker& c) {
  for (std::size_t i = 0; i < scene.output.passes.size(); ++i) {
    const Pass p = scene.output.passes[i];
    if (p != Pass::layers && p != Pass::cryptomatte) continue;
    c.error("output.passes[" + std::to_string(i) + "]",
            "output.passes: pass '" + std::string(enum_name(p)) +
                "' needs a scene with layers (it writes each layer's own channels)");
  }
}

// An explicit pose of a traced cage needs the count fixed by `cage.trace.vertices`.
void check_traced_pose_counts(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  const std::optional<int> n = scene.cage_trace->vertices;
  const std::string vertices = part.path("cage.trace.vertices");
  for (std::size_t k = 0; k < scene.timeline.keys.size(); ++k) {
    const PoseSpec& pose = scene.timeline.keys[k].pose;
    if (pose.base != PoseSpec::Base::vertices) continue;
    const std::string path = part.key(k) + ".pose";
    const std::string count = std::to_string(pose.vertices.size());
    if (!n) {
      c.error(path, path + ": lists " + count +
                        " vertices, but the traced cage's count is not fixed; set " + vertices +
                        ": " + count);
    } else if (int(pose.vertices.size()) != *n) {
      c.error(path, path + ": lists " + count + " vertices, but " + vertices + " is " +
                        std::to_string(*n));
    }
  }
}

// The checks of one image part; returns whether it is clean enough to resolve its poses.
bool check_part(const Part& part, Checker& c) {
  const Scene& scene = part.scene;
  const std::size_t errors_before = c.error_count();
  // A traced cage is not known before the image is read: its checks wait for it
  // (renderer/trace/traced_scene.h validates again), except explicit poses' counts.
  const bool cage_pending = scene.cage_trace && scene.cage.empty();
  if (cage_pending) check_traced_pose_counts(part, c);
  const bool cage_ok = c.parsed(part.path("cage")) && !cage_pending;
  if (cage_ok) check_cage(part, c);
  check_groups(part, c, cage_ok);
  check_open_edges(part, c, cage_ok);
  check_exterior(part, c);
  for (std::size_t k = 0; k < scene.timeline.keys.size(); ++k) check_pose(part, c, cage_ok, k);
  check_frames_increase(scene.timeline.keys, part.keys, c);
  check_green(part, c);
  check_passes(part, c);
  return c.error_count() == errors_before;
}

// Layer names: identifiers, not reserved, unique; parents: known, not the layer itself, no
// cycle.
void check_layer_names(const Scene& scene, Checker& c) {
  const auto& layers = scene.layers;
  auto at = [](std::size_t i, const char* field) {
    return "layers[" + std::to_string(i) + "]." + field;
  };
  auto parsed = [&](std::size_t i, const char* field) {
    return c.parsed("layers[" + std::to_string(i) + "]") && c.parsed(at(i, field));
  };
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (!parsed(i, "name")) continue;
    const std::string& name = layers[i].name;
    if (const std::string problem = layer_name_problem(name); !problem.empty()) {
      c.error(at(i, "name"), at(i, "name") + ": '" + name + "' " + problem);
      continue;
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (layers[j].name == name) {
        c.error(at(i, "name"), at(i, "name") + ": '" + name + "' is already the name of layers[" +
                                   std::to_string(j) + "]");
        break;
      }
    }
  }
  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t j = 0; j < layers.size(); ++j) {
      if (layers[j].name == name) return j;
    }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string& parent = layers[i].parent;
    if (parent.empty() || !parsed(i, "parent")) continue;
    const std::optional<std::size_t> p = find(parent);
    if (!p) {
      c.error(at(i, "parent"), at(i, "parent") + ": no layer is named '" + parent + "'");
      continue;
    }
    // Follow the chain up from i; coming back to i is a cycle (reported at each of its layers).
    std::vector<std::string> chain{layers[i].name};
    std::optional<std::size_t> up = p;
    while (up && *up != i && chain.size() <= layers.size()) {
      chain.push_back(layers[*up].name);
      up = layers[*up].parent.empty() ? std::nullopt : find(layers[*up].parent);
    }
    if (up && *up == i) {
      std::string cycle;
      for (const std::string& name : chain) cycle += name + " → ";
      c.error(at(i, "parent"),
              at(i, "parent") + ": parents form a cycle (" + cycle + layers[i].name + ")");
    }
  }
}

// Each order key lists every layer exactly once, by its name.
void check_order(const Scene& scene, Checker& c) {
  for (std::size_t k = 0; k < scene.order.size(); ++k) {
    const std::string path = "order[" + std::to_string(k) + "].layers";
    if (!c.parsed(path) || !c.parsed("order[" + std::to_string(k) + "]")) continue;
    const std::vector<std::string>& names = scene.order[k].layers;
    for (std::size_t j = 0; j < names.size(); ++j) {
      const std::string item = path + "[" + std::to_string(j) + "]";
      const bool known = std::any_of(scene.layers.begin(), scene.layers.end(),
                                     [&](const Layer& l) { return l.name == names[j]; });
      if (!known) {
        c.error(item, path + ": no layer is named '" + names[j] + "'");
      } else if (std::find(names.begin(), names.begin() + j, names[j]) != names.begin() + j) {
        c.error(item, path + ": layer '" + names[j] + "' is listed twice");
      }
    }
    std::string missing;
    for (const Layer& layer : scene.layers) {
      if (std::find(names.begin(), names.end(), layer.name) == names.end()) {
        missing += (missing.empty() ? "" : ", ") + layer.name;
      }
    }
    if (!missing.empty()) {
      c.error(path, path + ": every layer must be listed once, but " + missing +
                        (missing.find(',') == std::string::npos ? " is" : " are") + " missing");
    }
  }
  check_frames_increase(scene.order, "order", c);
}

template <typename T>
void check_keyed(const Keyed<T>& keyed, const std::string& path, Checker& c) {
  check_frames_increase(keyed.keys, path, c);
}

std::vector<Diagnostic> validate_layers(const Scene& scene, Checker& c) {
  std::vector<bool> clean;
  std::vector<Scene> parts;
  for (std::size_t i = 0; i < scene.layers.size(); ++i) {
    const Layer& layer = scene.layers[i];
    const std::string prefix = "layers[" + std::to_string(i) + "]";
    check_keyed(layer.offset, prefix + ".offset", c);
    check_keyed(layer.opacity, prefix + ".opacity", c);
    check_keyed(layer.visible, prefix + ".visible", c);
    parts.push_back(layer_scene(scene, i));
    clean.push_back(layer.has_cage() &&
                    check_part({parts.back(), prefix + ".", prefix + ".keys"}, c));
  }
  check_layer_names(scene, c);
  check_order(scene, c);
  // Resolving poses needs consistent keys, groups and vertex counts.
  if (c.clean()) {
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string prefix = "layers[" + std::to_string(i) + "]";
      if (clean[i] && !parts[i].cage.empty())
        check_key_pose_range({parts[i], prefix + ".", prefix + ".keys"}, c);
    }
  }
  return c.take();
}

static std::vector<Diagnostic> validate_parts(const Scene& scene, const UnparsedPaths& unparsed) {
  Checker c(scene, unparsed);
  if (!scene.layers.empty()) return validate_layers(scene, c);
  if (!c.parsed("layers")) return c.take();  // `layers:` written, but malformed
  const Part part{scene, "", "timeline.keys"};
  check_part(part, c);
  check_shot_passes(scene, c);
  // Resolving poses needs consistent keys, groups and vertex counts.
  if (c.clean()) check_key_pose_range(part, c);
  return c.take();
}

std::vector<Diagnostic> validate_scene(const Scene& scene, const UnparsedPaths& unparsed) {
  std::vector<Diagnostic> errors = validate_parts(scene, unparsed);
  for (Diagnostic& d : validate_skeleton(scene, unparsed)) errors.push_back(std::move(d));
  return errors;
}

std::vector<Diagnostic> validate_scene(const Scene& scene) {
  return validate_scene(scene, {});
}

}  // namespace morphox
