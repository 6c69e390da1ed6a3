#include "core/output_format.h"
#include "renderer/render/render_scene.h"

#include <algorithm>
#include <new>
#include <stdexcept>

#include "renderer/render/prepare.h"
#include "renderer/render/stopwatch.h"
#include "scene/scene_defaults.h"

namespace morphox {

double PrepareReport::other_seconds() const {
  return std::max(0.0, seconds - times.total());
}

namespace {

// Prepares the scene, saying which scene a failure came from: the libraries below (CGAL,
// Eigen, the coordinate routines) report only what went wrong, not for which input.
PreparedScene prepare_or_explain(const Scene& scene, CoordinateCache* cache, PrepareTimes* times,
                                 std::uint64_t memory_limit) {
  const std::string doing = "preparing '" + scene.file + "' (image '" + scene.image + "', " +
                            std::to_string(scene.cage.size()) + "-vertex cage)";
  try {
    return prepare_scene(scene, cache, times, memory_limit);
  } catch (const SceneError&) {
    throw;  // already located in the scene file
  } catch (const std::bad_alloc&) {
    throw std::runtime_error(doing + ": out of memory");
  } catch (const std::exception& e) {
    throw std::runtime_error(doing + ": " + e.what());
  }
}

}  // namespace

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
  Scene adjusted = scene;
  adjusted.output.depth = depth_for_output(report.output_pattern, scene.output.depth);
  CoordinateCache cache;
  cache.dir = job.cache_dir;
  const PreparedScene prepared = prepare_or_explain(
      adjusted, job.cache_dir.empty() ? nullptr : &cache, &prepare.times, job.memory_limit);
  prepare.seconds = preparing.seconds();
  prepare.cache_used = !job.cache_dir.empty();
  prepare.cache_lookup = cache.lookup;
  prepare.cache_stored = cache.stored;
  prepare.cache_store_error = cache.store_error;
  prepare.mesh_vertices = prepared.mesh.vertices.size();
  prepare.mesh_triangles = prepared.mesh.triangles.size();
  prepare.table_bytes = prepared.table.bytes();
  prepare.pose_basis_table = prepared.table.basis.has_value();
  prepare.basis_directions = prepared.table.basis ? prepared.table.basis->dimension() : 0;
  prepare.estimated_bytes = prepared.estimate.total();
  prepare.memory_limit = prepared.memory_limit;
  if (job.on_prepared) job.on_prepared(prepare);
  if (job.cancel && job.cancel->load()) {
    report.cancelled = true;
    return report;
  }

  SequenceOptions sequence;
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
