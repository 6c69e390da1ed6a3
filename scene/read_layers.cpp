// `layers:` and `order:` (docs/scene-format.md "Layers"): each layer's image fields, cage,
// groups, coordinates, sampling and keys are read by the same readers as the top level's, at
// the layer's path; offset, opacity and visible are keyed values. Names, parents and the
// order's lists are checked once everything is read (scene_validate.cpp).

#include "scene/read_sections.h"

namespace morphox::yaml_io {
namespace {

// A value given as a constant or as a list of keys `{frame, value[, ease]}`: the list form is a
// list of maps (a point's list holds numbers).
template <typename T, typename ReadValue>
void read_keyed(Reader& r, const Entry& e, const std::string& path, bool eased, Keyed<T>& out,
                ReadValue read_value) {
  const bool keyed = e.value.IsSequence() && e.value.size() > 0 && e.value[0].IsMap();
  if (!keyed) {
    read_value(e, path, out.value);
    return;
  }
  r.record(path, e.where());
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    const YAML::Node& node = e.value[i];
    const std::string key_path = index_path(path, i);
    ValueKey<T> key;
    key.location = to_location(node.Mark());
    auto f = eased ? r.map(node, key.location, key_path, {"frame", "value", "ease"})
                   : r.map(node, key.location, key_path, {"frame", "value"});
    if (!f) continue;
    if (const Entry* frame = r.required(*f, "frame", key_path)) {
      if (!r.integer(*frame, join_path(key_path, "frame"), key.frame)) r.fail(key_path);
    } else {
      r.fail(key_path);
    }
    if (const Entry* value = r.required(*f, "value", key_path)) {
      read_value(*value, join_path(key_path, "value"), key.value);
    }
    if (const Entry* ease = f->find("ease"))
      read_ease(r, *ease, join_path(key_path, "ease"), key.ease);
    out.keys.push_back(std::move(key));
  }
}

void read_layer(Reader& r, const YAML::Node& node, const std::string& path, Layer& layer) {
  layer.location = to_location(node.Mark());
  auto f =
      r.map(node, layer.location, path,
            {"name", "image", "layer", "image_colorspace", "cage", "groups", "coordinates",
             "sampling", "keys", "offset", "opacity", "visible", "parent", "attach", "weights"});
  if (!f) return;
  const auto at = [&](std::string_view key) { return join_path(path, key); };
  if (const Entry* name = r.required(*f, "name", path)) r.text(*name, at("name"), layer.name);
  if (const Entry* image = r.required(*f, "image", path)) {
    read_image_at(r, *image, at("image"), layer.image, layer.image_location);
  }
  if (const Entry* layer_name = f->find("layer")) {
    // Checked against the file when the scene is loaded (renderer/trace/traced_scene.h).
    if (r.text(*layer_name, at("layer"), layer.image_layer) && layer.image_layer.empty()) {
      r.error(layer_name->where(),
              at("layer") + ": must not be empty (leave the key out to read the file's image)");
      r.fail(at("layer"));
    }
  }
  if (const Entry* colour = f->find("image_colorspace")) {
    read_colorspace_at(r, *colour, at("image_colorspace"), layer.image_colorspace);
  }
  const Entry* cage = f->find("cage");
  if (cage) read_cage_at(r, *cage, at("cage"), layer.cage, layer.cage_location, layer.cage_trace);
  // What only a cage uses is refused on a layer without one rather than ignored.
  for (const char* needs_cage : {"groups", "coordinates", "keys", "weights"}) {
    const Entry* entry = f->find(needs_cage);
    if (!entry || cage) continue;
    r.error(to_location(entry->key_node.Mark()),
            at(needs_cage) +
                ": the layer has no cage (a layer without one is a static image; "
                "give it a cage to use " +
                needs_cage + ")");
    r.fail(at(needs_cage));
  }
  if (cage) {
    if (const Entry* e = f->find("groups")) read_groups_at(r, *e, at("groups"), layer.groups);
    if (const Entry* e = f->find("coordinates")) {
      read_coordinates_at(r, *e, at("coordinates"), layer.coordinates);
    }
    if (const Entry* e = f->find("keys")) read_keys_at(r, *e, at("keys"), layer.keys);
    if (const Entry* e = f->find("weights")) read_weights_at(r, *e, at("weights"), layer.weights);
  }
  if (const Entry* e = f->find("sampling")) read_sampling_at(r, *e, at("sampling"), layer.sampling);

  if (const Entry* e = f->find("offset")) {
    read_keyed(r, *e, at("offset"), true, layer.offset,
               [&](const Entry& v, const std::string& p, Vec2& out) { return r.vec2(v, p, out); });
  }
  if (const Entry* e = f->find("opacity")) {
    read_keyed(r, *e, at("opacity"), true, layer.opacity,
               [&](const Entry& v, const std::string& p, double& out) {
                 double value = 0.0;
                 if (!r.number(v, p, value)) return false;
                 if (!(value >= 0.0 && value <= 1.0)) {
                   r.error(v.where(), p + ": must lie in [0, 1], got " + v.value.Scalar());
                   return r.fail(p);
                 }
                 out = value;
                 return true;
               });
  }
  if (const Entry* e = f->find("visible")) {
    read_keyed(
        r, *e, at("visible"), false, layer.visible,
        [&](const Entry& v, const std::string& p, bool& out) { return r.boolean(v, p, out); });
  }
  if (const Entry* parent = f->find("parent")) {
    if (r.text(*parent, at("parent"), layer.parent) && layer.parent.empty()) {
      r.error(parent->where(), at("parent") + ": must not be empty (leave the key out for none)");
      r.fail(at("parent"));
    }
  }
  if (const Entry* attach = f->find("attach")) {
    if (r.text(*attach, at("attach"), layer.attach) && layer.attach.empty()) {
      r.error(attach->where(), at("attach") + ": must not be empty (leave the key out for none)");
      r.fail(at("attach"));
    }
  }
}

}  // namespace

void read_layers(Reader& r, const Entry& e) {
  const std::string path = "layers";
  if (!r.sequence(e, path)) return;
  if (e.value.size() == 0) {
    r.error(e.where(), path + ": must list at least one layer");
    r.fail(path);
    return;
  }
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    Layer layer;
    read_layer(r, e.value[i], index_path(path, i), layer);
    r.scene().layers.push_back(std::move(layer));
  }
}

void read_order(Reader& r, const Entry& e) {
  const std::string path = "order";
  if (!r.sequence(e, path)) return;
  for (std::size_t k = 0; k < e.value.size(); ++k) {
    const YAML::Node& node = e.value[k];
    const std::string key_path = index_path(path, k);
    OrderKey key;
    key.location = to_location(node.Mark());
    if (auto f = r.map(node, key.location, key_path, {"frame", "layers"})) {
      if (const Entry* frame = r.required(*f, "frame", key_path)) {
        r.integer(*frame, join_path(key_path, "frame"), key.frame);
      }
      const std::string list_path = join_path(key_path, "layers");
      if (const Entry* list = r.required(*f, "layers", key_path);
          list && r.sequence(*list, list_path)) {
        for (std::size_t j = 0; j < list->value.size(); ++j) {
          const YAML::Node& item = list->value[j];
          const SourceLocation item_at = to_location(item.Mark());
          const std::string item_path = index_path(list_path, j);
          r.record(item_path, item_at);
          if (!item.IsScalar()) {
            r.error(item_at, item_path + ": expected a layer name, got " + quoted_scalar(item));
            r.fail(list_path);
            continue;
          }
          key.layers.push_back(item.Scalar());
        }
      }
    } else {
      r.fail(key_path);
    }
    r.scene().order.push_back(std::move(key));
  }
}

}  // namespace morphox::yaml_io
