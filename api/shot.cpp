#include "morphox/shot.h"

#include <new>
#include <stdexcept>

#include "api/shot_impl.h"
#include "core/parallel.h"
#include "renderer/cache/coordinate_cache.h"
#include "renderer/render/frame_passes.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/prepare.h"
#include "renderer/render/sequence.h"
#include "renderer/render/stopwatch.h"

namespace morphox {

Shot::Shot(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

const std::vector<int>& Shot::frames() const {
  return impl_->scene.timeline.frames;
}

Canvas Shot::canvas() const {
  const RenderSettings& s = impl_->prepared.settings;
  return {s.canvas_width, s.canvas_height, s.canvas_offset};
}

const PrepareReport& Shot::report() const {
  return impl_->report;
}

const Scene& Shot::scene() const {
  return impl_->scene;
}

Image Shot::render(int frame) const {
  return impl_->run([&] { return render_frame(impl_->prepared, double(frame)); });
}

FramePlanes Shot::render_passes(int frame) const {
  const PreparedScene& prepared = impl_->prepared;
  if (prepared.settings.mapping != Mapping::forward) {
    throw std::logic_error("render_passes: data passes need the forward mapping");
  }
  const RenderedFrame rendered = impl_->run([&] {
    return render_frame_with_passes(prepared, double(frame),
                                    {Pass::st, Pass::coverage, Pass::motion});
  });
  FramePlanes planes;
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
  const PrepareControl control{options.cache_dir.empty() ? nullptr : &cache, &times,
                               options.memory_limit, options.on_phase, options.cancel};
  const Stopwatch preparing;
  impl->prepared = impl->run([&] { return prepare_scene_explained(impl->scene, control); });
  impl->report = prepare_report(impl->prepared, cache, !options.cache_dir.empty(),
                                times.trace + preparing.seconds(), times);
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
  job.write = frame_write_settings(shot.scene(), pattern);
  return shot.impl().run([&] { return render_sequence(shot.impl().prepared, job); });
}

}  // namespace morphox
