#include "renderer/trace/traced_scene.h"

#include <chrono>
#include <optional>

#include "morphox/load.h"
#include "renderer/image/image_io.h"
#include "renderer/image/layered_image.h"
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

namespace {

// Traces one cage (`prefix` "" for the scene's, "layers[2]." for a layer's) into `cage`;
// returns its problems, located in `scene`.
std::vector<Diagnostic> trace_into(const Scene& scene, const std::string& prefix,
                                   const std::string& image_path, SourceLocation image_location,
                                   const std::string& colorspace, const std::string& image_layer,
                                   CageTrace& trace, const TraceCache& cache,
                                   std::vector<Vec2>& cage, const TraceControl& control) {
  TraceOptions options = trace_options_for(trace);
  options.cancel = control.cancel;
  auto step = [&](std::string_view name) {
    if (control.on_step) control.on_step(name);
  };
  const std::string at = prefix + "cage.trace";
  if (const std::string error = trace_options_error(options); !error.empty()) {
    // The message starts with the option's name: point at that option.
    const std::string option = error.substr(0, error.find(':'));
    return {
        {scene.file, location_of(scene, at + "." + option), at + "." + error, at + "." + option}};
  }
  const auto start = std::chrono::steady_clock::now();
  AlphaPlane alpha;  // the trace reads nothing else of the image
  try {
    step("reading image alpha");
    alpha = read_source_alpha(image_path, colorspace, image_layer, control.cancel);
  } catch (const ImageIoError& e) {
    return {{scene.file, image_location, prefix + "image: " + e.what(), prefix + "image"}};
  }
  try {
    step("tracing");
    cage = trace_cage_cached(alpha, options, cache).vertices;
  } catch (const TraceError& e) {
    return {{scene.file, location_of(scene, at),
             at + ": cannot trace '" + image_path + "': " + e.what(), at}};
  }
  trace.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {};
}

// The problem with layer `index`'s pick of one layer of its image (`layer:`), located at
// `layers[i].layer` or `layers[i].image`.
std::optional<Diagnostic> layer_pick_diagnostic(const Scene& scene, std::size_t index) {
  const Layer& layer = scene.layers[index];
  const std::optional<LayerPickProblem> problem =
      layer_pick_problem(layer.image, layer.image_layer);
  if (!problem) return std::nullopt;
  const std::string field =
      "layers[" + std::to_string(index) + "]." + (problem->at_layer ? "layer" : "image");
  const SourceLocation at = problem->at_layer ? location_of(scene, field) : layer.image_location;
  return Diagnostic{scene.file, at, field + ": " + problem->message, field};
}

}  // namespace

std::vector<Diagnostic> resolve_traced_cage(Scene& scene, const TraceCache& cache,
                                            const TraceControl& control) {
  bool traced = false;
  if (scene.cage_trace && scene.cage.empty()) {
    if (std::vector<Diagnostic> errors =
            trace_into(scene, "", scene.image, scene.image_location, scene.image_colorspace,
                       scene.image_layer, *scene.cage_trace, cache, scene.cage, control);
        !errors.empty()) {
      return errors;
    }
    traced = true;
  }
  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < scene.layers.size(); ++i) {
    Layer& layer = scene.layers[i];
    // Checked from the file's structure, whether the layer is traced or not.
    if (std::optional<Diagnostic> problem = layer_pick_diagnostic(scene, i)) {
      problems.push_back(std::move(*problem));
      continue;
    }
    if (!layer.cage_trace || !layer.cage.empty()) continue;
    const std::string prefix = "layers[" + std::to_string(i) + "].";
    std::vector<Diagnostic> errors =
        trace_into(scene, prefix, layer.image, layer.image_location, layer.image_colorspace,
                   layer.image_layer, *layer.cage_trace, cache, layer.cage, control);
    problems.insert(problems.end(), errors.begin(), errors.end());
    traced = true;
  }
  if (!problems.empty()) return problems;
  return traced ? validate_scene(scene) : std::vector<Diagnostic>{};
}

std::vector<Diagnostic> resolve_traced_cage(Scene& scene) {
  return resolve_traced_cage(scene, TraceCache{default_trace_cache_dir()});
}

}  // namespace morphox
