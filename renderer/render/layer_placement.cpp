#include "renderer/render/layer_placement.h"

#include <stdexcept>
#include <string>

#include "morphox/errors.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/image/image_io.h"
#include "scene/layers.h"

namespace morphox {
namespace {

// The layer's image rectangle as its cage (layer_render_scene).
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
std::vector<std::size_t> placement_order(const std::vector<LayerMotion>& layers) {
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

}  // namespace

Scene layer_render_scene(const Scene& shot, std::size_t index) {
  Scene scene = layer_scene(shot, index);
  if (!shot.layers[index].has_cage()) give_image_rectangle_cage(scene);
  return scene;
}

ShotMotion shot_motion(const Scene& shot, std::vector<LayerMotion> layers) {
  if (layers.size() != shot.layers.size()) {
    throw std::invalid_argument("shot_motion: one motion per layer");
  }
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    const std::string& parent = shot.layers[i].parent;
    layers[i].parent = kNoParent;
    if (parent.empty()) continue;
    for (std::size_t p = 0; p < shot.layers.size(); ++p) {
      if (shot.layers[p].name == parent) layers[i].parent = p;
    }
    if (layers[i].parent == kNoParent) {
      throw std::invalid_argument("layer '" + shot.layers[i].name + "': no parent layer '" +
                                  parent + "'");
    }
  }
  ShotMotion motion;
  if (shot.skeleton) {
    motion.skeleton =
        std::make_shared<const SkeletonEvaluator>(*shot.skeleton, shot.timeline.interpolation);
    for (std::size_t i = 0; i < shot.layers.size(); ++i) {
      const std::string& bone = shot.layers[i].attach;
      layers[i].attach = bone.empty() ? -1 : motion.skeleton->bone_index(bone);
      if (!bone.empty() && layers[i].attach < 0) {
        throw std::invalid_argument("layer '" + shot.layers[i].name + "': no bone '" + bone + "'");
      }
    }
  }
  motion.placement_order = placement_order(layers);
  motion.layers = std::move(layers);
  return motion;
}

ShotMotion shot_motion(const Scene& shot) {
  std::vector<LayerMotion> layers;
  for (std::size_t i = 0; i < shot.layers.size(); ++i) {
    const Scene scene = layer_render_scene(shot, i);
    layers.push_back({TimelineEvaluator(scene), scene.cage});
  }
  return shot_motion(shot, std::move(layers));
}

std::vector<LayerPlacement> place_layers(const Scene& shot, const ShotMotion& motion, double time,
                                         Vec2 window_origin) {
  std::vector<LayerPlacement> placed(motion.layers.size());
  std::vector<BoneMatrix> bones;
  if (motion.skeleton) bones = motion.skeleton->world_at(time);
  for (std::size_t i : motion.placement_order) {
    const LayerMotion& layer = motion.layers[i];
    const Pose own = layer.timeline.pose_at(time);
    const Vec2 offset = value_at(shot.layers[i].offset, time);
    LayerPlacement& p = placed[i];
    if (layer.attach >= 0) {
      // Rigid on the bone, in canvas pixels; drawn as pose + shift like a child.
      const BoneMatrix& bone = bones.at(std::size_t(layer.attach));
      p.offset = offset;
      p.cage.resize(own.size());
      p.pose.resize(own.size());
      for (std::size_t k = 0; k < own.size(); ++k) {
        p.cage[k] = bone(own[k] + offset);
        p.pose[k] = p.cage[k] - p.offset;
      }
    } else if (layer.parent == kNoParent) {
      p.offset = offset;
      p.pose = own;
      p.cage = own;
      for (Vec2& v : p.cage) v += offset;
    } else {
      // In the parent's rest space (its source pixels), then carried by its map of this time.
      const LayerPlacement& up = placed[layer.parent];
      const std::vector<Vec2>& rest = motion.layers[layer.parent].rest_cage;
      p.offset = up.offset + offset;
      p.cage.resize(own.size());
      p.pose.resize(own.size());
      for (std::size_t k = 0; k < own.size(); ++k) {
        p.cage[k] = mean_value_map(rest, up.cage, own[k] + offset);
        // Drawn as pose + shift: the pose stays near the layer's own source pixels, where
        // the table's displacement form is most precise.
        p.pose[k] = p.cage[k] - p.offset;
      }
    }
    p.shift = p.offset - window_origin;
  }
  return placed;
}

Vec2 mean_value_map(std::span<const Vec2> rest, std::span<const Vec2> posed, Vec2 point) {
  std::vector<double> lambda(rest.size());
  mean_value_coordinates(rest, point, lambda);
  Vec2 out{0.0, 0.0};
  for (std::size_t i = 0; i < rest.size(); ++i) out += lambda[i] * posed[i];
  return out;
}

}  // namespace morphox
