#include "scene/layers.h"

#include <algorithm>
#include <cctype>

#include "scene/easing.h"

namespace morphox {
namespace {

// Index of the key in force at `frame`: the last key at or before it, 0 before the first.
template <typename T>
std::size_t key_in_force(const std::vector<ValueKey<T>>& keys, double frame) {
  std::size_t k = 0;
  while (k + 1 < keys.size() && double(keys[k + 1].frame) <= frame) ++k;
  return k;
}

template <typename T>
T interpolated(const Keyed<T>& keyed, double frame) {
  const auto& keys = keyed.keys;
  if (keys.empty()) return keyed.value;
  if (frame <= double(keys.front().frame)) return keys.front().value;
  if (frame >= double(keys.back().frame)) return keys.back().value;
  const std::size_t k = key_in_force(keys, frame);
  const ValueKey<T>& a = keys[k];
  const ValueKey<T>& b = keys[k + 1];
  if (frame == double(a.frame)) return a.value;
  const double s =
      apply_easing(a.ease, (frame - double(a.frame)) / (double(b.frame) - double(a.frame)));
  return (1.0 - s) * a.value + s * b.value;
}

}  // namespace

double value_at(const Keyed<double>& keyed, double frame) {
  return interpolated(keyed, frame);
}

Vec2 value_at(const Keyed<Vec2>& keyed, double frame) {
  return interpolated(keyed, frame);
}

bool value_at(const Keyed<bool>& keyed, double frame) {
  if (keyed.keys.empty()) return keyed.value;
  return keyed.keys[key_in_force(keyed.keys, frame)].value;
}

double opacity_at(const Layer& layer, double frame) {
  return std::clamp(value_at(layer.opacity, frame), 0.0, 1.0);
}

std::vector<std::size_t> layer_order_at(const Scene& scene, double frame) {
  std::vector<std::size_t> order;
  if (scene.order.empty()) {
    for (std::size_t i = 0; i < scene.layers.size(); ++i) order.push_back(i);
    return order;
  }
  std::size_t k = 0;
  while (k + 1 < scene.order.size() && double(scene.order[k + 1].frame) <= frame) ++k;
  for (const std::string& name : scene.order[k].layers) {
    const auto it = std::find_if(scene.layers.begin(), scene.layers.end(),
                                 [&](const Layer& layer) { return layer.name == name; });
    if (it != scene.layers.end()) order.push_back(std::size_t(it - scene.layers.begin()));
  }
  return order;
}

std::string layer_name_problem(const std::string& name) {
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name.front())) ||
      !std::all_of(name.begin(), name.end(), word_char)) {
    return "is not a name: layer names are letters, digits and '_', not starting with a digit";
  }
  for (const char* pass : {"rgba", "st", "coverage", "forward", "motion"}) {
    if (name == pass) return "is reserved: it names the channels of a pass";
  }
  if (name.starts_with("Crypto"))
    return "is reserved: names beginning with 'Crypto' are Cryptomatte's";
  return "";
}

bool layer_is_skinned(const Scene& shot, std::size_t index) {
  const Layer& layer = shot.layers.at(index);
  return shot.skeleton && layer.has_cage() && layer.parent.empty() && layer.attach.empty();
}

Scene layer_scene(const Scene& shot, std::size_t index) {
  const Layer& layer = shot.layers.at(index);
  Scene scene;
  scene.file = shot.file;
  scene.base_dir = shot.base_dir;
  scene.version = shot.version;
  scene.image = layer.image;
  scene.image_location = layer.image_location;
  scene.image_colorspace = layer.image_colorspace;
  scene.image_layer = layer.image_layer;
  scene.canvas.size = shot.canvas.size;
  scene.canvas.fit = shot.canvas.fit;
  scene.canvas.margin = shot.canvas.margin;
  scene.cage = layer.cage;
  scene.cage_location = layer.cage_location;
  scene.cage_trace = layer.cage_trace;
  scene.groups = layer.groups;
  scene.coordinates = layer.coordinates;
  scene.sampling = layer.sampling;
  scene.timeline = shot.timeline;
  scene.timeline.keys = layer.keys;
  scene.output = shot.output;
  scene.output_location = shot.output_location;
  if (layer_is_skinned(shot, index)) {
    scene.skeleton = shot.skeleton;
    scene.weights = layer.weights;
    scene.skinned = true;
    scene.skin_offset = layer.offset;
  }
  const std::string prefix = "layers[" + std::to_string(index) + "]";
  for (const auto& [path, at] : shot.locations) {
    if (path == "" || path.starts_with("timeline") || path.starts_with("output") ||
        path.starts_with("canvas") || path.starts_with("skeleton")) {
      scene.locations[path] = at;
    } else if (path == prefix) {
      scene.locations[""] = at;
    } else if (path.starts_with(prefix + ".")) {
      const std::string field = path.substr(prefix.size() + 1);
      scene.locations[field.starts_with("keys") ? "timeline." + field : field] = at;
    }
  }
  return scene;
}

std::string shot_field(std::size_t index, const std::string& field) {
  const std::string prefix = "layers[" + std::to_string(index) + "]";
  if (field.empty()) return prefix;
  if (field.starts_with("timeline.keys")) return prefix + "." + field.substr(9);
  if (field.starts_with("timeline") || field.starts_with("output") || field.starts_with("canvas") ||
      field.starts_with("skeleton")) {
    return field;
  }
  return prefix + "." + field;
}

}  // namespace morphox
