#include "renderer/render/shot_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "core/parallel.h"
#include "renderer/composite/cryptomatte.h"
#include "renderer/render/canvas_fit.h"
#include "renderer/render/deformed_mesh.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/motion_blur.h"
#include "renderer/render/render_internal.h"
#include "renderer/render/render_pose.h"
#include "scene/layers.h"

namespace morphox {

std::vector<LayerPlacement> place_layers(const PreparedShot& shot, double time) {
  return place_layers(shot.scene, shot.motion, time, shot.window.origin);
}

namespace {

void scale_pixels(Image& image, float factor) {
  if (factor == 1.0f) return;
  for (float& v : image.pixels()) v *= factor;
}

// Whether layer i is drawn at `time` (visible, opacity above 0, selected), and its opacity.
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

// The pixels of a window a layer may draw: [x0, x1) × [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return std::max(0, x1 - x0); }
  int height() const { return std::max(0, y1 - y0); }
};

// A layer drawn alone: `image` covers `rect` of the window (transparent outside it).
struct LayerImage {
  Image image;
  PixelRect rect;
  // The premultiplied RGBA at window pixel (x, y), which must lie in rect.
  const float* at(int x, int y) const { return image.at(x - rect.x0, y - rect.y0); }
};

// Layer i's mesh at `placed`, placed over the window's pixels its drawn triangles touch only:
// deformed once, the drawn box found from those vertices, the mesh moved into that box by
// whole pixels and placed there. Forward mapping; `rect` is empty when nothing is drawn.
struct CroppedMesh {
  DeformedMesh deformed;
  PixelRect rect;
};

CroppedMesh crop_layer_mesh(const PreparedShot& shot, std::size_t i, const LayerPlacement& placed,
                            const std::atomic<bool>* cancel) {
  const PreparedScene& prepared = shot.layers[i].prepared;
  const int width = shot.window.width, height = shot.window.height;
  std::vector<Vec2> vertices = deformed_canvas_vertices(prepared, placed.pose, placed.shift);
  DrawnBounds bounds;
  add_drawn_vertices(prepared, vertices, bounds);
  if (bounds.empty()) return {};
  auto clamp = [](double v, int hi) { return int(std::clamp(v, 0.0, double(hi))); };
  const PixelRect rect{clamp(std::floor(bounds.x0), width), clamp(std::floor(bounds.y0), height),
                       clamp(std::ceil(bounds.x1), width), clamp(std::ceil(bounds.y1), height)};
  if (rect.width() == 0 || rect.height() == 0) return {};
  const Vec2 corner{double(rect.x0), double(rect.y0)};
  for (Vec2& v : vertices) v = v - corner;
  const RenderSettings& settings = prepared.settings;
  CroppedMesh cropped{place_mesh(prepared.mesh, std::move(vertices), rect.width(), rect.height(),
                                 settings.exterior == Exterior::deform, prepared.drawn_triangles,
                                 prepared.boundary_edges),
                      rect};
  cropped.deformed.cancel = cancel;
  return cropped;
}

// Layer i drawn alone at `placed` (crop_layer_mesh; inverse mapping draws the whole window).
LayerImage draw_layer(const PreparedShot& shot, std::size_t i, const LayerPlacement& placed,
                      const std::atomic<bool>* cancel) {
  const PreparedScene& prepared = shot.layers[i].prepared;
  if (prepared.settings.mapping != Mapping::forward) {
    return {render_pose(prepared, placed.pose, placed.shift, cancel),
            {0, 0, shot.window.width, shot.window.height}};
  }
  CroppedMesh cropped = crop_layer_mesh(shot, i, placed, cancel);
  if (cropped.rect.width() == 0) return {};
  return {render_detail::draw_mesh(prepared, cropped.deformed, prepared.mesh.vertices),
          cropped.rect};
}

// Premultiplied `over` of `front` onto the window-sized `back`, in place: back = front + back ·
// (1 − αfront), where front is not transparent.
void over(const LayerImage& front, Image& back) {
  const PixelRect r = front.rect;
  parallel_for(std::size_t(r.y0), std::size_t(r.y0 + r.height()), [&](std::size_t row) {
    const float* f = front.at(r.x0, int(row));
    float* b = back.at(r.x0, int(row));
    for (int k = 0; k < 4 * r.width(); k += 4) {
      const float keep = 1.0f - f[k + 3];
      for (int c = 0; c < 4; ++c) b[k + c] = f[k + c] + b[k + c] * keep;
    }
  });
}

// sum += layer, sum window-sized (allocated, transparent, when empty).
void add_layer_into(Image& sum, const LayerImage& layer, int width, int height) {
  if (sum.pixels().empty()) sum = Image(width, height);
  const PixelRect r = layer.rect;
  for (int row = r.y0; row < r.y0 + r.height(); ++row) {
    const float* f = layer.at(r.x0, row);
    float* s = sum.at(r.x0, row);
    for (int k = 0; k < 4 * r.width(); ++k) s[k] += f[k];
  }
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
  std::vector<LayerImage> images;
  std::vector<std::size_t> order;  // back to front, drawn layers only
};

// Every layer's state at `time` (`at`, one per layer) and a sample with its images sized and
// the drawn layers' order, to be drawn.
SampleLayers start_sample(const PreparedShot& shot, double time, LayerSelection selection,
                          std::vector<LayerAtTime>& at) {
  SampleLayers sample;
  sample.images.resize(shot.layers.size());
  at.resize(shot.layers.size());
  for (std::size_t i = 0; i < shot.layers.size(); ++i) at[i] = layer_at(shot, i, time, selection);
  for (std::size_t i : layer_order_at(shot.scene, time)) {
    if (at[i].drawn) sample.order.push_back(i);
  }
  return sample;
}

SampleLayers draw_layers(const PreparedShot& shot, double time, LayerSelection selection,
                         const std::vector<LayerPlacement>& placed,
                         const std::atomic<bool>* cancel) {
  std::vector<LayerAtTime> at;
  SampleLayers sample = start_sample(shot, time, selection, at);
  // Layers in parallel (each parallel inside too): frames alone may leave cores idle.
  parallel_for(0, sample.order.size(), [&](std::size_t k) {
    const std::size_t i = sample.order[k];
    LayerImage image = draw_layer(shot, i, placed[i], cancel);
    scale_pixels(image.image, at[i].opacity);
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
      const LayerImage& layer = sample.images[*it];
      const PixelRect r = layer.rect;
      if (int(row) < r.y0 || int(row) >= r.y0 + r.height()) continue;  // transparent there
      const float* px = layer.at(r.x0, int(row));
      float* const c = coverage[*it].data() + first;
      for (int x = r.x0; x < r.x0 + r.width(); ++x) {
        const float alpha = px[4 * (x - r.x0) + 3];
        c[x] += alpha * through[std::size_t(x)];
        through[std::size_t(x)] *= 1.0f - alpha;
      }
    }
  });
}

}  // namespace

Image render_shot_frame(const PreparedShot& shot, double frame, LayerSelection selection,
                        const std::atomic<bool>* cancel) {
  const std::vector<double> times = motion_blur_sample_times(shot.scene.output.motion_blur, frame);
  Image sum;
  for (double t : times) {
    const SampleLayers sample = draw_layers(shot, t, selection, place_layers(shot, t), cancel);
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

// A window-sized plane of `channels` values per pixel holding `part` (rect-sized) at `rect`,
// zero elsewhere.
FramePasses::Plane expand_plane(const FramePasses::Plane& part, PixelRect rect, int channels,
                                int width, int height) {
  FramePasses::Plane full;
  full.assign(std::size_t(width) * std::size_t(height) * std::size_t(channels), 0.0f);
  const std::size_t n = std::size_t(rect.width()) * std::size_t(channels);
  for (int row = 0; row < rect.height(); ++row) {
    const float* from = part.data() + std::size_t(row) * n;
    float* to =
        full.data() + (std::size_t(rect.y0 + row) * std::size_t(width) + std::size_t(rect.x0)) *
                          std::size_t(channels);
    std::copy(from, from + n, to);
  }
  return full;
}

// The data passes of layer i at `now` (the frame's pose), moving to `next` for motion, on the
// window; with `rgba`, its RGBA drawn in the same pass over its (cropped) mesh.
FramePasses layer_data_passes(const PreparedShot& shot, std::size_t i, const LayerPlacement& now,
                              const LayerPlacement& next, const std::vector<Pass>& passes,
                              LayerImage* rgba, const std::atomic<bool>* cancel) {
  const PreparedScene& prepared = shot.layers[i].prepared;
  const int width = shot.window.width, height = shot.window.height;
  CroppedMesh cropped = crop_layer_mesh(shot, i, now, cancel);
  const PixelRect rect = cropped.rect;
  if (rect.width() == 0) return zero_passes(passes, width, height);
  std::vector<Vec2> moved;
  if (wants_pass(passes, Pass::motion)) {
    moved = deformed_canvas_vertices(prepared, next.pose, next.shift);
    const Vec2 corner{double(rect.x0), double(rect.y0)};
    for (Vec2& v : moved) v = v - corner;
  }
  Image image;
  const FramePasses part =
      render_data_passes(prepared, cropped.deformed, moved, passes, rgba ? &image : nullptr);
  if (rgba) *rgba = {std::move(image), rect};
  FramePasses out;
  out.width = width;
  out.height = height;
  if (!part.st.empty()) out.st = expand_plane(part.st, rect, 2, width, height);
  if (!part.coverage.empty()) out.coverage = expand_plane(part.coverage, rect, 1, width, height);
  if (!part.motion.empty()) out.motion = expand_plane(part.motion, rect, 2, width, height);
  return out;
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
                                        const std::vector<Pass>& passes, LayerSelection selection,
                                        const std::atomic<bool>* cancel) {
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
    std::vector<LayerAtTime> at;
    SampleLayers sample = start_sample(shot, frame, selection, at);
    parallel_for(0, count, [&](std::size_t i) {
      if (!selection.draws(i)) return;
      if (!at[i].drawn) {
        layer_passes[i] = zero_passes(data, width, height);
        return;
      }
      LayerImage rgba;
      layer_passes[i] = layer_data_passes(shot, i, now[i], next.empty() ? now[i] : next[i], data,
                                          blurred ? nullptr : &rgba, cancel);
      scale_pixels(rgba.image, at[i].opacity);
      sample.images[i] = std::move(rgba);
    });
    if (!blurred) at_frame = std::move(sample);
  }

  Image sum;
  std::vector<Image> layer_sums(want_layers ? count : 0);
  std::vector<std::vector<float>> coverage(want_crypto ? count : 0);
  for (std::vector<float>& c : coverage) c.assign(pixels, 0.0f);
  for (double t : times) {
    const SampleLayers sample =
        at_frame ? std::move(*at_frame)
                 : draw_layers(shot, t, selection, place_layers(shot, t), cancel);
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
      for (std::size_t i : sample.order)
        add_layer_into(layer_sums[i], sample.images[i], width, height);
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
