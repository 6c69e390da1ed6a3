#include "renderer/trace/traced_scene.h"

#include "morphox/load.h"
#include "renderer/image/image_io.h"
#include "scene/scene_io.h"

namespace morphox {

TraceOptions trace_options_for(const CageTrace& trace) {
  TraceOptions options;
  if (trace.alpha) options.alpha = *trace.alpha;
  options.margin = trace.margin;
  options.tolerance = trace.tolerance;
  options.vertices = trace.vertices;
  options.largest = trace.largest;
  return options;
}

std::vector<Diagnostic> resolve_traced_cage(Scene& scene, const TraceCache& cache) {
  if (!scene.cage_trace || !scene.cage.empty()) return {};
  const TraceOptions options = trace_options_for(*scene.cage_trace);
  if (const std::string error = trace_options_error(options); !error.empty()) {
    // The message starts with the option's name: point at that option.
    const std::string option = error.substr(0, error.find(':'));
    return {{scene.file, location_of(scene, "cage.trace." + option), "cage.trace." + error}};
  }
  Image image;
  try {
    image = read_source_image(scene.image, scene.image_colorspace);
  } catch (const ImageIoError& e) {
    return {{scene.file, scene.image_location, std::string("image: ") + e.what()}};
  }
  try {
    scene.cage = trace_cage_cached(image, options, cache).vertices;
  } catch (const TraceError& e) {
    return {{scene.file, location_of(scene, "cage.trace"),
             "cage.trace: cannot trace '" + scene.image + "': " + e.what()}};
  }
  return validate_scene(scene);
}

std::vector<Diagnostic> resolve_traced_cage(Scene& scene) {
  return resolve_traced_cage(scene, TraceCache{default_trace_cache_dir()});
}

}  // namespace morphox
