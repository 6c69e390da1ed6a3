#include "morphox/shot.h"

#include <new>
#include <stdexcept>

#include "api/shot_impl.h"
#include "core/parallel.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/render/canvas_fit.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "renderer/render/shot_frame.h"
#include "renderer/render/stopwatch.h"

namespace morphox {

std::size_t layer_index(const Shot::Impl& impl, const std::string& name) {
  if (!impl.layered) {
    throw std::invalid_argument("layer '" + name + "': the scene has no layers");
  }
  const std::optional<std::size_t> i = find_layer(*impl.layered, name);
  if (!i) throw std::invalid_argument("the shot has no layer named '" + name + "'");
  return *i;
}

namespace {

// The layer `name` of a shot, for render --layer and render_layer.
LayerSelection solo_layer(const Shot::Impl& impl, const std::string& name) {
  return {layer_index(impl, name)};
}

// A shot's report: the phases summed over its layers (one report's times, kept by prepare),
// the sizes of all meshes and tables.
PrepareReport layered_report(const PreparedShot& shot, const CoordinateCache& cache,
                             bool cache_used, double seconds, const PrepareTimes& times) {
  PrepareReport report =
      prepare_report(shot.layers.front().prepared, cache, cache_used, seconds, times);
  report.mesh_vertices = report.mesh_triangles = report.table_bytes = 0;
  report.estimated_bytes = 0;
  report.basis_directions = 0;
  report.pose_basis_table = false;
  for (const PreparedLayer& layer : shot.layers) {
    const PreparedScene& p = layer.prepared;
    report.mesh_vertices += p.mesh.vertices.size();
    report.mesh_triangles += p.mesh.triangles.size();
    report.table_bytes += p.table.bytes();
    report.estimated_bytes += p.estimate.total();
    if (p.table.basis) {
      report.pose_basis_table = true;
      report.basis_directions += p.table.basis->dimension();
    }
  }
  return report;
}

}  // namespace

Shot::Shot(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

const std::vector<int>& Shot::frames() const {
  return impl_->scene.timeline.frames;
}

Canvas Shot::canvas() const {
  if (impl_->layered) {
    const ShotWindow& w = impl_->layered->window;
    return {w.width, w.height, {0.0, 0.0}, w.origin};
  }
  const RenderSettings& s = impl_->prepared.settings;
  const Vec2 origin =
      impl_->scene.canvas.fit ? impl_->scene.canvas.offset - s.canvas_offset : Vec2{0.0, 0.0};
  return {s.canvas_width, s.canvas_height, s.canvas_offset, origin};
}

const PrepareReport& Shot::report() const {
  return impl_->report;
}

const Scene& Shot::scene() const {
  return impl_->scene;
}

std::vector<std::string> Shot::layers() const {
  std::vector<std::string> names;
  if (impl_->layered) {
    for (const PreparedLayer& layer : impl_->layered->layers) names.push_back(layer.name);
  }
  return names;
}

Image Shot::render(int frame, const std::atomic<bool>* cancel) const {
  if (impl_->layered) {
    return impl_->run(
        [&] { return render_shot_frame(*impl_->layered, double(frame), {}, cancel); });
  }
  return impl_->run([&] { return render_frame(impl_->prepared, double(frame), cancel); });
}

Image Shot::render_layer(int frame, const std::string& name,
                         const std::atomic<bool>* cancel) const {
  const LayerSelection solo = solo_layer(*impl_, name);
  return impl_->run(
      [&] { return render_shot_frame(*impl_->layered, double(frame), solo, cancel); });
}

FramePlanes Shot::render_passes(int frame, const std::atomic<bool>* cancel) const {
  const std::vector<Pass> data{Pass::st, Pass::coverage, Pass::motion};
  FramePlanes planes;
  if (impl_->layered) {
    ShotFrame rendered = impl_->run([&] {
      return render_shot_frame_with_passes(*impl_->layered, double(frame), data, {}, cancel);
    });
    planes.width = rendered.rgba.width();
    planes.height = rendered.rgba.height();
    planes.planes = std::move(rendered.planes);
    return planes;
  }
  const PreparedScene& prepared = impl_->prepared;
  if (prepared.settings.mapping != Mapping::forward) {
    throw std::logic_error("render_passes: data passes need the forward mapping");
  }
  const RenderedFrame rendered =
      impl_->run([&] { return render_frame_with_passes(prepared, double(frame), data, cancel); });
  planes.width = rendered.passes.width;
  planes.height = rendered.passes.height;
  for (const DataLayer& layer : exr_layers(rendered.passes)) {
    planes.planes.push_back({layer.layer, layer.channels,
                             std::vector<float>(layer.values.begin(), layer.values.end())});
  }
  return planes;
}

Shot prepare(const Scene& scene, const PrepareOptions& options) {
  auto impl = std::make_shared<Shot::Impl>();
  impl->scene = scene;
  impl->arena = std::make_unique<TaskArena>(options.threads);
  CoordinateCache cache;
  cache.dir = options.cache_dir.string();
  PrepareTimes times;
  times.trace = scene.cage_trace ? scene.cage_trace->seconds : 0.0;
  for (const Layer& layer : scene.layers) {
    if (layer.cage_trace) times.trace += layer.cage_trace->seconds;
  }
  const PrepareControl control{options.cache_dir.empty() ? nullptr : &cache,
                               &times,
                               options.memory_limit,
                               options.on_phase,
                               options.cancel,
                               options.on_step};
  const Stopwatch preparing;
  const bool cache_used = !options.cache_dir.empty();
  if (!scene.layers.empty()) {
    impl->layered = impl->run([&] { return prepare_layered_shot(impl->scene, control); });
    impl->report =
        layered_report(*impl->layered, cache, cache_used, times.trace + preparing.seconds(), times);
    return Shot(std::move(impl));
  }
  impl->prepared = impl->run([&] { return prepare_scene_explained(impl->scene, control); });
  if (scene.canvas.fit) {
    const ShotWindow window = impl->run([&] { return fit_window(impl->prepared, impl->scene); });
    apply_window(impl->prepared, impl->scene, window);
  }
  impl->report =
      prepare_report(impl->prepared, cache, cache_used, times.trace + preparing.seconds(), times);
  return Shot(std::move(impl));
}

SequenceReport render_sequence(const Shot& shot, const std::vector<int>& frames,
                               const std::string& pattern, const SequenceOptions& options) {
  SequenceJob job;
  static_cast<SequenceOptions&>(job) = options;
  job.frames = frames;
  job.output_pattern = pattern;
  // The scene's depth and compression, or the pattern format's defaults when they are for
  // another (a PNG scene written to EXR).
  FrameWriteSettings write = frame_write_settings(shot.scene(), pattern);
  // A fitted window says where it lies on the canvas (the EXR data window's origin).
  const Vec2 origin = shot.canvas().origin;
  write.origin_x = int(origin.x);
  write.origin_y = int(origin.y);
  const Shot::Impl& impl = shot.impl();
  if (!impl.layered) {
    if (!options.layer.empty()) solo_layer(impl, options.layer);  // throws: no layers
    job.write = write;
    return impl.run([&] { return render_sequence(impl.prepared, job); });
  }
  const PreparedShot& layered = *impl.layered;
  const LayerSelection selection =
      options.layer.empty() ? LayerSelection{} : solo_layer(impl, options.layer);
  // PNG and the other formats carry the composite alone.
  const bool exr = pattern.ends_with(".exr");
  const std::vector<Pass>& passes = shot.scene().output.passes;
  const bool extra = exr && has_data_passes(passes);
  const FrameRendering render = [&](double frame) {
    FrameToWrite out;
    if (!extra) {
      out.rgba = render_shot_frame(layered, frame, selection, options.cancel);
      return out;
    }
    auto rendered = std::make_shared<ShotFrame>(
        render_shot_frame_with_passes(layered, frame, passes, selection, options.cancel));
    out.rgba = std::move(rendered->rgba);
    out.layers = rendered->exr_layers();
    out.attributes = rendered->attributes;
    out.storage = std::move(rendered);
    return out;
  };
  return impl.run([&] { return render_sequence(render, job, write); });
}

}  // namespace morphox
