#pragma once
/// Layers of a shot (docs/scene-format.md "Layers"): their keyed values evaluated at a frame,
/// the draw order at a frame, the rules for names, and one layer's image part as a
/// single-image scene.

#include <cstddef>
#include <string>
#include <vector>

#include "morphox/load.h"
#include "morphox/scene.h"

namespace morphox {

/// The value at `frame` (fractional frames allowed): between keys k and k+1 the straight line
/// from key k's value to key k+1's, at key k's eased local time (apply_easing, easing.h; an
/// overshooting ease extrapolates); at a key its value exactly; before the first key the first
/// value, after the last the last. No keys: the constant `value`.
double value_at(const Keyed<double>& keyed, double frame);
Vec2 value_at(const Keyed<Vec2>& keyed, double frame);
/// Stepped: key k's value from its frame until the next key's (easing has no effect).
bool value_at(const Keyed<bool>& keyed, double frame);

/// A layer's opacity at `frame`: value_at clamped to [0, 1] (an overshooting ease may leave it).
double opacity_at(const Layer& layer, double frame);

/// The layers' indices (into Scene::layers), back to front, at `frame`: the order key in force
/// (stepped: the last key at or before the frame; before the first key, the first key's
/// order), or the list order when the scene has no order keys. Names an order key does not
/// know are skipped (the loader refuses them).
std::vector<std::size_t> layer_order_at(const Scene& scene, double frame);

// layer_name_problem(name), the rules for names, is public: morphox/load.h.

/// Whether the shot's skeleton skins layer `index`: the shot has one, and the layer a cage and
/// neither `parent` nor `attach`.
bool layer_is_skinned(const Scene& shot, std::size_t index);

/// Layer `index` of `shot` as a single-image scene: its image, colour space, image layer
/// (`layer:` → Scene::image_layer), cage (or trace),
/// groups, coordinates, sampling and keys, with the shot's file, folder, fps, frames,
/// interpolation, canvas size and output; for a skinned layer (layer_is_skinned) the shot's
/// skeleton, the layer's weights and its offset as Scene::skin_offset. The canvas offset is [0, 0]
/// and the background transparent: placing the layer (offset, parent, opacity, visibility, order)
/// is the compositor's. Locations are the layer's, renamed (`layers[2].keys[1]` →
/// `timeline.keys[1]`, `layers[2].cage` → `cage`), so location_of finds them at the layer's fields.
Scene layer_scene(const Scene& shot, std::size_t index);

/// The path in the shot of field `field` of layer_scene(shot, index), the renaming above
/// undone: `image` → `layers[2].image`, `timeline.keys[1]` → `layers[2].keys[1]`, "" →
/// `layers[2]`; the shot's own fields (the rest of `timeline`, `output`, `canvas`) unchanged.
std::string shot_field(std::size_t index, const std::string& field);

}  // namespace morphox
