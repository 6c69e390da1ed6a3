#include "scene/scene_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "morphox/load.h"
#include "scene/read_sections.h"
#include "scene/scene_defaults.h"
#include "scene/scene_overrides.h"
#include "scene/scene_validate.h"
#include "scene/scene_value.h"
#include "scene/yaml_reader.h"

namespace morphox {
namespace {

using namespace yaml_io;
namespace fs = std::filesystem;

// The top level's image, cage, groups, coordinates and sampling: a single-image scene.
void read_single_image_fields(Reader& r, const Fields& f) {
  Scene& scene = r.scene();
  if (const Entry* image = r.required(f, "image", "")) {
    read_image_at(r, *image, "image", scene.image, scene.image_location);
  }
  if (const Entry* colour = f.find("image_colorspace")) {
    read_colorspace_at(r, *colour, "image_colorspace", scene.image_colorspace);
  }
  if (const Entry* cage = r.required(f, "cage", "")) read_cage(r, *cage);
  if (const Entry* e = f.find("groups")) read_groups(r, *e);
  if (const Entry* e = f.find("coordinates")) read_coordinates(r, *e);
  if (const Entry* e = f.find("sampling")) read_sampling(r, *e);
  if (const Entry* e = f.find("weights")) read_weights_at(r, *e, "weights", scene.weights);
}

// With `layers:`, what belongs to each layer is an error at its key; so are the timeline's keys
// and the canvas offset (each layer has its own).
void refuse_single_image_fields(Reader& r, const Fields& f) {
  auto refuse = [&](const YAML::Node& key_node, const std::string& path) {
    r.error(to_location(key_node.Mark()),
            path +
                ": belongs to each layer in a scene with 'layers' (give it in the layers "
                "that need it)");
    r.fail(path);
  };
  for (const char* key :
       {"image", "image_colorspace", "cage", "groups", "coordinates", "sampling", "weights"}) {
    if (const Entry* e = f.find(key)) refuse(e->key_node, key);
  }
  auto refuse_inside = [&](const char* section, const char* key) {
    const Entry* e = f.find(section);
    if (!e || !e->value.IsMap()) return;
    for (auto it = e->value.begin(); it != e->value.end(); ++it) {
      const YAML::Node key_node = it->first;
      if (key_node.IsScalar() && key_node.Scalar() == key) {
        refuse(key_node, std::string(section) + "." + key);
      }
    }
  };
  refuse_inside("timeline", "keys");
  refuse_inside("canvas", "offset");
}

void read_scene(Reader& r, const YAML::Node& root) {
  Scene& scene = r.scene();
  if (!root.IsDefined() || root.IsNull()) {
    r.error({1, 1}, "the scene is empty (expected at least 'morphox: 1', 'image' and 'cage')");
    r.fail("cage");
    return;
  }
  auto f = r.map(root, to_location(root.Mark()), "",
                 {"morphox", "image", "image_colorspace", "canvas", "cage", "groups", "coordinates",
                  "sampling", "timeline", "output", "layers", "order", "skeleton", "weights"});
  if (!f) {
    r.fail("cage");
    return;
  }

  if (const Entry* version = r.required(*f, "morphox", "")) {
    int v = 0;
    if (r.integer(*version, "morphox", v)) {
      scene.version = v;
      if (v != 1) {
        r.error(version->where(), "morphox: scene format version " + std::to_string(v) +
                                      " is not supported (this program reads version 1)");
      }
    }
  }
  const Entry* layers = f->find("layers");
  if (layers) {
    refuse_single_image_fields(r, *f);
  } else {
    read_single_image_fields(r, *f);
  }
  // Sections are read in a fixed order (coordinates before timeline) whatever their order in
  // the file; diagnostics are sorted by position afterwards.
  if (const Entry* e = f->find("canvas")) read_canvas(r, *e);
  if (const Entry* e = f->find("timeline")) read_timeline(r, *e);
  if (const Entry* e = f->find("output")) read_output(r, *e);
  if (layers) read_layers(r, *layers);
  if (const Entry* e = f->find("skeleton")) read_skeleton(r, *e);
  if (scene.skeleton && !layers) {
    // Bones are in canvas pixels: the cage's source pixels sit at the canvas offset.
    scene.skinned = true;
    scene.skin_offset.value = scene.canvas.offset;
  }
  if (const Entry* order = f->find("order")) {
    if (layers) {
      read_order(r, *order);
    } else {
      r.error(to_location(order->key_node.Mark()),
              "order: is the draw order of layers, but the scene has no 'layers'");
      r.fail("order");
    }
  }
  if (layers && !scene.locations.contains("canvas.size")) {
    const Entry* canvas = f->find("canvas");
    r.error(canvas ? canvas->where() : f->location,
            std::string(canvas ? "canvas" : "the scene") +
                ": a scene with layers needs canvas.size ([width, height] or fit): there is no "
                "single image to take the size from");
    r.fail("canvas.size");
  }

  // Without `timeline.frames`, the frames from the first key to the last.
  if (!scene.locations.contains("timeline.frames")) {
    scene.timeline.frames = scene_default_frames(scene);
  }
}

// Loads the scene from `root`, the document of a file of `file_lines` lines: `overrides` are
// applied to it, then it is read and validated.
SceneLoadResult load_scene_root(YAML::Node root, int file_lines,
                                const std::vector<std::string>& overrides, const std::string& file,
                                const std::string& base_dir) {
  SceneLoadResult result;
  Scene& scene = result.scene;
  scene.file = file;
  scene.base_dir = base_dir;
  UnparsedPaths unparsed;
  const std::vector<OverrideLines> override_lines =
      apply_overrides(root, overrides, file_lines + 2, result.errors);
  if (!result.errors.empty()) return result;
  Reader reader(scene, result.errors, unparsed);
  reader.set_file_lines(file_lines);
  read_scene(reader, root);
  for (Diagnostic& d : validate_scene(scene, unparsed)) result.errors.push_back(std::move(d));
  std::stable_sort(result.errors.begin(), result.errors.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::pair(a.location.line, a.location.column) <
                            std::pair(b.location.line, b.location.column);
                   });
  attribute_to_overrides(result.errors, override_lines);
  return result;
}

// Every recorded position of the scene set to none (line 0), its fields kept: a scene loaded
// from a document built in code has no file positions to report.
void forget_locations(std::vector<Key>& keys) {
  for (Key& key : keys) {
    key.location = {};
    key.pose.location = {};
    for (PoseOperation& op : key.pose.operations) op.location = {};
  }
}

template <typename T>
void forget_locations(Keyed<T>& keyed) {
  for (ValueKey<T>& key : keyed.keys) key.location = {};
}

void forget_locations(Scene& scene) {
  for (auto& [path, at] : scene.locations) at = {};
  scene.image_location = scene.cage_location = scene.output_location = {};
  forget_locations(scene.timeline.keys);
  for (Layer& layer : scene.layers) {
    layer.location = layer.image_location = layer.cage_location = {};
    forget_locations(layer.keys);
    forget_locations(layer.offset);
    forget_locations(layer.opacity);
    forget_locations(layer.visible);
  }
  for (OrderKey& key : scene.order) key.location = {};
  if (scene.skeleton) {
    scene.skeleton->location = {};
    for (Bone& bone : scene.skeleton->bones) bone.location = {};
    for (SkeletonKey& key : scene.skeleton->keys) key.location = {};
  }
}

}  // namespace

SourceLocation location_of(const Scene& scene, const std::string& path) {
  std::string p = path;
  while (true) {
    if (auto it = scene.locations.find(p); it != scene.locations.end()) return it->second;
    auto cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  if (auto it = scene.locations.find(""); it != scene.locations.end()) return it->second;
  return {};
}

SceneLoadResult load_scene_string(const std::string& text, const std::string& file,
                                  const std::string& base_dir) {
  return load_scene_string(text, std::vector<std::string>{}, file, base_dir);
}

SceneLoadResult load_scene_string(const std::string& text,
                                  const std::vector<std::string>& overrides,
                                  const std::string& file, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SceneLoadResult result;
    result.scene.file = file;
    result.scene.base_dir = base_dir;
    SourceLocation at = to_location(e.mark);
    result.errors.push_back({file, at, "invalid YAML: " + e.msg});
    return result;
  }
  return load_scene_root(root, line_count(text), overrides, file, base_dir);
}

SceneLoadResult load_scene_document(const SceneValue& value,
                                    const std::vector<std::string>& overrides,
                                    const std::string& file, const std::string& base_dir) {
  // The document's nodes have no positions: yaml-cpp places every node built in code at line
  // 1, column 1, so the document counts as one line and overrides are parsed from line 3 on.
  SceneLoadResult result = load_scene_root(yaml_node_of(value), 1, overrides, file, base_dir);
  for (Diagnostic& d : result.errors) {
    if (d.file == file) d.location = {};
  }
  forget_locations(result.scene);
  return result;
}

SceneLoadResult load_scene_file(const std::string& path) {
  return load_scene_file(path, std::vector<std::string>{});
}

SceneLoadResult load_scene_file(const std::string& path,
                                const std::vector<std::string>& overrides) {
  std::string text;
  std::string base_dir = ".";
  if (path == "-") {
    std::ostringstream buffer;
    buffer << std::cin.rdbuf();
    text = buffer.str();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      SceneLoadResult result;
      result.scene.file = path;
      result.errors.push_back(
          {path, {}, std::string("cannot read the scene file: ") + std::strerror(errno)});
      return result;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) base_dir = parent.string();
  }
  return load_scene_string(text, overrides, path, base_dir);
}

}  // namespace morphox
