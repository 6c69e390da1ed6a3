#include "renderer/render/layered_shot.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <utility>

#include "morphox/errors.h"
#include "morphox/load.h"
#include "renderer/image/image_io.h"
#include "renderer/render/canvas_fit.h"
#include "scene/layers.h"

namespace morphox {
namespace {

// The layer's image rectangle as its cage: a layer without a cage is drawn through the same
// mesh renderer as any other (filter, antialiased edges, passes) and carried by its parent.
void give_image_rectangle_cage(Scene& layer) {
  ImageSize size;
  try {
    size = read_image_size(layer.image, layer.image_layer);
  } catch (const ImageIoError& e) {
    throw SceneError({Diagnostic{layer.file, layer.image_location,
                                 "cannot read image '" + layer.image + "': " + e.what(), "image"}});
  }
  const double w = size.width;
  const double h = size.height;
  layer.cage = {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}};
  layer.coordinates = CoordinateSettings{};
  // Nothing lies outside the rectangle to draw.
  layer.coordinates.exterior = Exterior::clear;
}

// Parents before their children, else the list order.
std::vector<std::size_t> placement_order(const std::vector<PreparedLayer>& layers) {
  std::vector<std::size_t> order;
  std::vector<bool> placed(layers.size(), false);
  while (order.size() < layers.size()) {
    const std::size_t before = order.size();
    for (std::size_t i = 0; i < layers.size(); ++i) {
      if (placed[i]) continue;
      const std::size_t p = layers[i].parent;
      if (p != kNoParent && !placed[p]) continue;
      placed[i] = true;
      order.push_back(i);
    }
    // Validation refuses cycles; a scene built in code that has one is refused here.
    if (order.size() == before) throw std::invalid_argument("the layers' parents form a cycle");
  }
  return order;
}

// Layer `index` of `shot` as the scene prepare_scene builds: canvas offset 0 (the shot places
// it), the window's size once known.
Scene layer_render_scene(const Scene& shot, std::size_t index) {
  Scene scene = layer_scene(shot, index);
  if (!shot.layers[index].has_cage()) give_image_rectangle_cage(scene);
  return scene;
}

// prepare_scene_explained names the scene; a shot's failure also names the layer.
PreparedScene prepare_layer(const Scene& shot, const Scene& scene, std::size_t index,
                            const PrepareControl& control) {
  try {
    return prepare_scene_explained(scene, control);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const SceneError*>(&e) || dynamic_cast<const Cancelled*>(&e)) throw;
    throw std::runtime_error("layer '" + shot.layers[index].name + "': " + e.what());
  }
}

// The budget covers all layers: the sum of their estimates, each planned for its own header's
// size, against the one limit, before any is built.
void check_shot_budget(const Scene& shot, const std::vector<Scene>& scenes,
                       std::uint64_t memory_limit) {
  std::uint64_t total = 0;
  std::uint64_t limit = 0;
  for (const Scene& scene : scenes) {
    const Preflight preflight = preflight_scene(scene, SourceSize::header, memory_limit);
    if (preflight.problem) throw SceneError({*preflight.problem});
    if (!preflight.plan) continue;  // sized when read; its own check then applies
    if (preflight.plan->memory_problem) throw SceneError({*preflight.plan->memory_problem});
    total += preflight.plan->estimate.total();
    limit = preflight.plan->memory_limit;
  }
  if (limit > 0 && total > limit) {
    throw SceneError({Diagnostic{
        shot.file, location_of(shot, "layers"),
        "layers: the shot needs an estimated " + std::to_string(total / 1000000) + " MB for its " +
            std::to_string(scenes.size()) + " layers, over the limit of " +
            std::to_string(limit / 1000000) +
            " MB (--memory-limit); render fewer layers at once (--layer) or raise the limit",
        "layers"}});
  }
}

}  // namespace

PreparedShot prepare_layered_shot(const Scene& shot, const PrepareControl& control) {
  if (shot.layers.empty()) throw std::invalid_argument("prepare_layered_shot: no layers");
  PreparedShot prepared;
  prepared.scene = shot;
  prepared.background = shot.canvas.background;
  std::vector<Scene> scenes;
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    scenes.push_back(layer_render_scene(shot, i));
  }
  check_shot_budget(shot, scenes, control.memory_limit);
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    PreparedLayer layer;
    layer.name = shot.layers[i].name;
    layer.prepared = prepare_layer(shot, scenes[i], i, control);
    prepared.layers.push_back(std::move(layer));
  }
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    if (shot.layers[i].parent.empty()) continue;
    const std::optional<std::size_t> p = find_layer(prepared, shot.layers[i].parent);
    if (!p)
      throw std::invalid_argument("layer '" + shot.layers[i].name + "': no parent layer '" +
                                  shot.layers[i].parent + "'");
    prepared.layers[i].parent = *p;
  }
  prepared.placement_order = placement_order(prepared.layers);
  if (shot.canvas.fit) {
    prepared.window = fit_window(prepared);
  } else {
    prepared.window = {(*shot.canvas.size)[0], (*shot.canvas.size)[1], {0.0, 0.0}};
  }
  for (PreparedLayer& layer : prepared.layers) {
    layer.prepared.settings.canvas_width = prepared.window.width;
    layer.prepared.settings.canvas_height = prepared.window.height;
  }
  return prepared;
}

std::optional<std::size_t> find_layer(const PreparedShot& shot, const std::string& name) {
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    if (shot.layers[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace morphox
