#include "renderer/render/layered_shot.h"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <utility>

#include "morphox/errors.h"
#include "morphox/load.h"
#include "renderer/render/canvas_fit.h"
#include "scene/layers.h"

namespace morphox {
namespace {

// `work()`, its scene problems named by their fields in the shot: those of layer `index`'s
// scene (layer_scene) name its fields (`image`), which the shot names `layers[2].image`.
template <typename Work>
auto for_layer(std::size_t index, Work&& work) {
  try {
    return work();
  } catch (const SceneError& e) {
    std::vector<Diagnostic> diagnostics = e.diagnostics();
    for (Diagnostic& d : diagnostics) {
      if (!d.field.empty()) d.field = shot_field(index, d.field);
    }
    throw SceneError(std::move(diagnostics));
  }
}

// A layer with a parent is drawn at its parent's map of its poses, one attached to a bone at
// the bone's transform of them: no combinations of its keys.
bool carried(const Scene& shot, std::size_t index) {
  return !shot.layers[index].parent.empty() || !shot.layers[index].attach.empty();
}

// prepare_scene_explained names the scene; a shot's failure also names the layer.
PreparedScene prepare_layer(const Scene& shot, const Scene& scene, std::size_t index,
                            const PrepareControl& control) {
  PrepareControl layer_control = control;
  layer_control.poses_beyond_keys = carried(shot, index);
  try {
    return prepare_scene_explained(scene, layer_control);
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
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Preflight preflight = for_layer(i, [&] {
      Preflight p = preflight_scene(scenes[i], SourceSize::header, memory_limit, carried(shot, i));
      if (p.problem) throw SceneError({*p.problem});
      if (p.plan && p.plan->memory_problem) throw SceneError({*p.plan->memory_problem});
      return p;
    });
    if (!preflight.plan) continue;  // sized when read; its own check then applies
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
    scenes.push_back(for_layer(i, [&] { return layer_render_scene(shot, i); }));
  }
  check_shot_budget(shot, scenes, control.memory_limit);
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    PreparedLayer layer;
    layer.name = shot.layers[i].name;
    layer.prepared = for_layer(i, [&] { return prepare_layer(shot, scenes[i], i, control); });
    prepared.layers.push_back(std::move(layer));
  }
  std::vector<LayerMotion> motion;
  for (const PreparedLayer& layer : prepared.layers) {
    motion.push_back({layer.prepared.timeline, layer.prepared.settings.rest_cage});
  }
  prepared.motion = shot_motion(shot, std::move(motion));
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
