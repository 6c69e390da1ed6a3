#pragma once
/// `cage: {trace: …}` scenes (docs/scene-format.md "cage"): the rest cage is traced from the
/// scene's image when the scene is used, so the scene follows a changed image.

#include <atomic>
#include <functional>
#include <string_view>
#include <vector>

#include "morphox/diagnostic.h"
#include "morphox/scene.h"
#include "renderer/trace/trace_cache.h"
#include "renderer/trace/trace_cage.h"

namespace morphox {

/// The trace_cage options a scene's `cage.trace` asks for.
TraceOptions trace_options_for(const CageTrace& trace);

/// How resolve_traced_cage runs, besides its cache.
struct TraceControl {
  /// Set from any thread to stop: polled while the alpha is read and between the trace's steps
  /// (core/cancel.h); resolve_traced_cage then throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  /// Called as each step starts: "reading image alpha", "tracing" (progress display).
  std::function<void(std::string_view)> on_step;
};

/// For a scene with `cage_trace` and no cage yet (and for each layer with one): reads the
/// image's alpha (of its Scene::image_layer / Layer::image_layer when it names one), traces the
/// cage into `scene.cage` (`layer.cage`) (from `cache` when it holds this alpha's and options'
/// cage, else traced and stored there; trace_cache.h: the key is the alpha itself, so two
/// layers of one file have their own entries) and validates the scene again now that its
/// vertices are known (groups, moves, open edges); `cage_trace->seconds` says how long each
/// took. First, for every layer, traced or not, checks its pick of one layer of a layered
/// image from the file's structure alone (layered_image.h: `layer:` on an image without
/// layers, a name the file does not have, a layered file without `layer:`). Returns every
/// problem, located in the scene (an unreadable image at `image:`, a bad option or a fully
/// transparent image at `cage.trace`, or at `layers[i].image` / `layers[i].layer` /
/// `layers[i].cage.trace`); empty on success. Cages given explicitly are left alone. Throws
/// ImageModuleError if the image module is missing, Cancelled once control.cancel is set.
std::vector<Diagnostic> resolve_traced_cage(Scene& scene, const TraceCache& cache,
                                            const TraceControl& control = {});

/// The same with the user's cache (default_trace_cache_dir()).
std::vector<Diagnostic> resolve_traced_cage(Scene& scene);

}  // namespace morphox
