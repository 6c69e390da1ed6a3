#include "renderer/render/render_scene.h"

#include <algorithm>
#include <new>
#include <stdexcept>

#include "renderer/render/prepare.h"
#include "renderer/render/stopwatch.h"

namespace morphox {

std::string output_pattern_for(const Scene& scene, const std::string& requested) {
  return requested.empty() ? scene.output.path : requested;
}

RenderSceneReport render_scene(const Scene& scene, const RenderJob& job) {
  RenderSceneReport report;
  report.output_pattern = output_pattern_for(scene, job.output_pattern);
  // Refused before preparing: nothing is computed or cached for a render that cannot run.
  if (job.existing == ExistingFiles::refuse) {
    refuse_existing_outputs(report.output_pattern, job.frames);
  }
  if (job.on_preparing) job.on_preparing();

  const Stopwatch preparing;
  PrepareReport& prepare = report.prepare;
  CoordinateCache cache;
  cache.dir = job.cache_dir;
  const PreparedScene prepared = prepare_scene_explained(
      scene,
      PrepareControl{
          job.cache_dir.empty() ? nullptr : &cache, &prepare.times, job.memory_limit, {}, nullptr});
  prepare =
      prepare_report(prepared, cache, !job.cache_dir.empty(), preparing.seconds(), prepare.times);
  if (job.on_prepared) job.on_prepared(prepare);
  if (job.cancel && job.cancel->load()) {
    report.cancelled = true;
    return report;
  }

  SequenceJob sequence;
  sequence.frames = job.frames;
  sequence.output_pattern = report.output_pattern;
  // Refuse is checked again there: a file that appeared while preparing is not overwritten.
  sequence.existing = job.existing;
  sequence.cancel = job.cancel;
  sequence.on_frame_done = job.on_frame_done;
  report.frames_started = true;
  report.frames = render_sequence(prepared, sequence);
  report.cancelled = report.frames.cancelled;
  return report;
}

}  // namespace morphox
