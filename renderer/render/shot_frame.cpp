#include "renderer/render/shot_frame.h"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "core/parallel.h"
#include "renderer/composite/cryptomatte.h"
#include "renderer/coordinates/mean_value.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/motion_blur.h"
#include "renderer/render/render_pose.h"
#include "scene/layers.h"

namespace morphox {

Vec2 mean_value_map(std::span<const Vec2> rest, std::span<const Vec2> posed, Vec2 point) {
  std::vector<double> lambda(rest.size());
  mean_value_coordinates(rest, point, lambda);
  Vec2 out{0.0, 0.0};
  for (std::size_t i = 0; i < rest.size(); ++i) out += lambda[i] * posed[i];
  return out;
}

std::vector<LayerPlacement> place_layers(const PreparedShot& shot, double time) {
  std::vector<LayerPlacement> placed(shot.layers.size());
  for (std::size_t i : shot.placement_order) {
    const PreparedLayer& layer = shot.layers[i];
    const Pose own = layer.prepared.timeline.pose_at(time);
    const Vec2 offset = value_at(shot.scene.layers[i].offset, time);
    LayerPlacement& p = placed[i];
    if (layer.parent == kNoParent) {
      p.offset = offset;
      p.pose = own;
      p.cage = own;
      for (Vec2& v : p.cage) v += offset;
    } else {
      // In the parent's rest space (its source pixels), then carried by its map of this time.
      const LayerPlacement& up = placed[layer.parent];
      const std::vector<Vec2>& rest = shot.layers[layer.parent].prepared.settings.rest_cage;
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
    p.shift = p.offset - shot.window.origin;
  }
  return placed;
}

namespace {

void scale_pixels(Image& image, float factor) {
  if (factor == 1.0f) return;
  for (float& v : image.pixels()) v *= factor;
}

// Layer i at `time`, alone on the window after its opacity; nullopt when not drawn then.
struct LayerAtTime {
  bool drawn = false;
  float opacity = 1.0f;
};

LayerAtTime layer_at(const PreparedShot& shot, std::size_t i, double time,
                     LayerSelection selection) {
  const Layer& layer = shot.scene.layers[i];
  LayerAtTime at;
  at.opacity = float(opacity_at(layer, time));
  at.drawn = selection.draws(i) && value_at(layer.visible, time) && at.opacity > 0.0f;
  return at;
}

// Premultiplied `over` of `front` onto `back`, in place: back = front + back · (1 − αfront).
void over(const Image& front, Image& back) {
  const std::span<const float> f = front.pixels();
  const std::span<float> b = back.pixels();
  parallel_for(0, std::size_t(back.height()), [&](std::size_t row) {
    const std::size_t begin = row * std::size_t(back.width()) * 4;
    const std::size_t end = begin + std::size_t(back.width()) * 4;
    for (std::size_t k = begin; k < end; k += 4) {
      const float keep = 1.0f - f[k + 3];
      for (int c = 0; c < 4; ++c) b[k + c] = f[k + c] + b[k + c] * keep;
    }
  });
}

Image background_image(const PreparedShot& shot, LayerSelection selection) {
  Image out(shot.window.width, shot.window.height);
  if (selection.solo) return out;  // alone on a transparent canvas
  const std::array<float, 4>& bg = shot.background;
  if (bg == std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f}) return out;
  for (std::size_t k = 0; k < out.pixels().size(); k += 4) {
    for (int c = 0; c < 4; ++c) out.pixels()[k + c] = bg[c];
  }
  return out;
}

// What one sample time of a frame draws: each layer alone (after opacity; empty when not
// drawn), and the draw order then.
struct SampleLayers {
  std::vector<Image> images;
  std::vector<std::size_t> order;  // back to front, drawn layers only
};

SampleLayers draw_layers(const PreparedShot& shot, double time, LayerSelection selection,
                         const std::vector<LayerPlacement>& placed) {
  SampleLayers sample;
  sample.images.resize(shot.layers.size());
  std::vector<LayerAtTime> at(shot.layers.size());
  for (std::size_t i = 0; i < shot.layers.size(); ++i) at[i] = layer_at(shot, i, time, selection);
  for (std::size_t i : layer_order_at(shot.scene, time)) {
    if (at[i].drawn) sample.order.push_back(i);
  }
  // Layers in parallel (each parallel inside too): frames alone may leave cores idle.
  parallel_for(0, sample.order.size(), [&](std::size_t k) {
    const std::size_t i = sample.order[k];
    Image image = render_pose(shot.layers[i].prepared, placed[i].pose, placed[i].shift);
    scale_pixels(image, at[i].opacity);
    sample.images[i] = std::move(image);
  });
  return sample;
}

Image composite(const PreparedShot& shot, const SampleLayers& sample, LayerSelection selection) {
  Image out = background_image(shot, selection);
  for (std::size_t i : sample.order) over(sample.images[i], out);
  return out;
}

void add_into(Image& sum, const Image& image) {
  for (std::size_t k = 0; k < sum.pixels().size(); ++k) sum.pixels()[k] += image.pixels()[k];
}

// Each drawn layer's visible contribution α_i · Π(1 − α_front) at every pixel, added to
// coverage[i] (width × height each).
void add_visible_coverage(const SampleLayers& sample, std::vector<std::vector<float>>& coverage,
                          int width, int height) {
  parallel_for(0, std::size_t(height), [&](std::size_t row) {
    std::vector<float> through(std::size_t(width), 1.0f);  // Π(1 − α) of the layers in front
    const std::size_t first = row * std::size_t(width);
    for (auto it = sample.order.rbegin(); it != sample.order.rend(); ++it) {
      const std::span<const float> px = sample.images[*it].pixels();
      float* const c = coverage[*it].data();
      for (std::size_t x = 0; x < std::size_t(width); ++x) {
        const float alpha = px[4 * (first + x) + 3];
        c[first + x] += alpha * through[x];
        through[x] *= 1.0f - alpha;
      }
    }
  });
}

}  // namespace

Image render_shot_frame(const PreparedShot& shot, double frame, LayerSelection selection) {
  const std::vector<double> times = motion_blur_sample_times(shot.scene.output.motion_blur, frame);
  Image sum;
  for (double t : times) {
    const SampleLayers sample = draw_layers(shot, t, selection, place_layers(shot, t));
    Image image = composite(shot, sample, selection);
    if (sum.pixels().empty()) {
      sum = std::move(image);
    } else {
      add_into(sum, image);
    }
  }
  if (times.size() > 1) scale_pixels(sum, 1.0f / float(times.size()));
  return sum;
}

std::vector<DataLayer> ShotFrame::exr_layers() const {
  std::vector<DataLayer> layers;
  for (const PassPlane& plane : planes) {
    // A layer alone is colour, written at the frame's depth; the data passes and the
    // Cryptomatte's ids and coverages stay float.
    const bool colour = plane.channels.size() == 4 && plane.channels[0] == "R" &&
                        !plane.layer.starts_with(kCryptomatteLayer);
    layers.push_back({plane.layer, plane.channels, plane.values, colour});
  }
  return layers;
}

namespace {

// The data passes of layer i at `frame` (its pose then), with its RGBA drawn in the same
// pass when `rgba` is given.
FramePasses layer_data_passes(const PreparedShot& shot, std::size_t i,
                              const std::vector<LayerPlacement>& now,
                              const std::vector<LayerPlacement>& next,
                              const std::vector<Pass>& passes, Image* rgba) {
  const PreparedScene& prepared = shot.layers[i].prepared;
  DeformedMesh deformed = deformed_mesh(prepared, now[i].pose, now[i].shift);
  std::vector<Vec2> moved;
  if (wants_pass(passes, Pass::motion)) {
    moved = deformed_canvas_vertices(prepared, next[i].pose, next[i].shift);
  }
  return render_data_passes(prepared, deformed, moved, passes, rgba);
}

// The data passes of a layer the frame does not draw: zero, so every frame has its channels.
FramePasses zero_passes(const std::vector<Pass>& data, int width, int height) {
  FramePasses passes;
  passes.width = width;
  passes.height = height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  if (wants_pass(data, Pass::st)) passes.st.assign(2 * pixels, 0.0f);
  if (wants_pass(data, Pass::coverage)) passes.coverage.assign(pixels, 0.0f);
  if (wants_pass(data, Pass::motion)) passes.motion.assign(2 * pixels, 0.0f);
  return passes;
}

// The planes of one layer's data passes, named `<layer>.st` etc.
void add_layer_planes(const std::string& name, const FramePasses& passes,
                      std::vector<PassPlane>& planes) {
  for (const DataLayer& layer : exr_layers(passes)) {
    planes.push_back({name + "." + layer.layer, layer.channels,
                      std::vector<float>(layer.values.begin(), layer.values.end())});
  }
}

PassPlane rgba_plane(const std::string& name, const Image& image) {
  return {
      name, {"R", "G", "B", "A"}, std::vector<float>(image.pixels().begin(), image.pixels().end())};
}

}  // namespace

ShotFrame render_shot_frame_with_passes(const PreparedShot& shot, double frame,
                                        const std::vector<Pass>& passes, LayerSelection selection) {
  const int width = shot.window.width;
  const int height = shot.window.height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  const std::size_t count = shot.layers.size();
  const bool want_rgba = wants_pass(passes, Pass::rgba);
  const bool want_layers = wants_pass(passes, Pass::layers);
  const bool want_crypto = wants_pass(passes, Pass::cryptomatte);
  std::vector<Pass> data;
  for (Pass p : {Pass::st, Pass::coverage, Pass::motion}) {
    if (wants_pass(passes, p)) data.push_back(p);
  }
  const std::vector<double> times = motion_blur_sample_times(shot.scene.output.motion_blur, frame);
  const bool blurred = times.size() > 1;

  // The data passes, of the pose at the frame; unblurred, each layer's RGBA is drawn in the
  // same pass over its mesh.
  std::vector<FramePasses> layer_passes(count);
  std::optional<SampleLayers> at_frame;
  if (!data.empty()) {
    const std::vector<LayerPlacement> now = place_layers(shot, frame);
    std::vector<LayerPlacement> next;
    if (wants_pass(data, Pass::motion)) next = place_layers(shot, frame + 1);
    SampleLayers sample;
    sample.images.resize(count);
    std::vector<LayerAtTime> at(count);
    for (std::size_t i = 0; i < count; ++i) at[i] = layer_at(shot, i, frame, selection);
    for (std::size_t i : layer_order_at(shot.scene, frame)) {
      if (at[i].drawn) sample.order.push_back(i);
    }
    parallel_for(0, count, [&](std::size_t i) {
      if (!selection.draws(i)) return;
      if (!at[i].drawn) {
        layer_passes[i] = zero_passes(data, width, height);
        return;
      }
      Image rgba;
      layer_passes[i] = layer_data_passes(shot, i, now, next, data, blurred ? nullptr : &rgba);
      if (!rgba.pixels().empty()) {
        scale_pixels(rgba, at[i].opacity);
        sample.images[i] = std::move(rgba);
      }
    });
    if (!blurred) at_frame = std::move(sample);
  }

  Image sum;
  std::vector<Image> layer_sums(want_layers ? count : 0);
  std::vector<std::vector<float>> coverage(want_crypto ? count : 0);
  for (std::vector<float>& c : coverage) c.assign(pixels, 0.0f);
  for (double t : times) {
    const SampleLayers sample =
        at_frame ? std::move(*at_frame) : draw_layers(shot, t, selection, place_layers(shot, t));
    at_frame.reset();
    if (want_rgba) {
      Image image = composite(shot, sample, selection);
      if (sum.pixels().empty()) {
        sum = std::move(image);
      } else {
        add_into(sum, image);
      }
    }
    if (want_layers) {
      for (std::size_t i : sample.order) {
        if (layer_sums[i].pixels().empty()) {
          layer_sums[i] = sample.images[i];
        } else {
          add_into(layer_sums[i], sample.images[i]);
        }
      }
    }
    if (want_crypto) add_visible_coverage(sample, coverage, width, height);
  }
  const float scale = 1.0f / float(times.size());

  ShotFrame out;
  if (want_rgba) {
    if (blurred) scale_pixels(sum, scale);
    out.rgba = std::move(sum);
  } else {
    out.rgba = Image::size_only(width, height);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!selection.draws(i)) continue;
    const std::string& name = shot.layers[i].name;
    if (want_layers) {
      Image& image = layer_sums[i];
      if (image.pixels().empty()) image = Image(width, height);
      if (blurred) scale_pixels(image, scale);
      out.planes.push_back(rgba_plane(name, image));
    }
    if (!data.empty()) add_layer_planes(name, layer_passes[i], out.planes);
  }
  if (want_crypto) {
    CryptomatteRanks ranks(width, height);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < count; ++i) {
      if (!selection.draws(i)) continue;
      names.push_back(shot.layers[i].name);
      if (blurred) {
        for (float& c : coverage[i]) c *= scale;
      }
      ranks.add(cryptomatte_id(names.back()), coverage[i]);
    }
    for (int g = 0; g < ranks.groups(); ++g) {
      out.planes.push_back({std::string(kCryptomatteLayer) + "0" + std::to_string(g),
                            {"R", "G", "B", "A"},
                            ranks.group(g)});
    }
    for (auto& [name, value] : cryptomatte_metadata(kCryptomatteLayer, names)) {
      out.attributes.push_back({name, value});
    }
  }
  return out;
}

}  // namespace morphox
