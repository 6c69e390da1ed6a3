#pragma once
/// A prepared shot: everything frames need, computed once from a Scene, then rendered to
/// memory or to files from any number of threads.

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "morphox/errors.h"
#include "morphox/export.h"
#include "morphox/frames.h"
#include "morphox/image.h"
#include "morphox/report.h"
#include "morphox/scene.h"
#include "morphox/sequence.h"

namespace morphox {

/// The phases of prepare, in the order they run (some may be skipped: a cache hit builds no
/// mesh and no coordinates).
enum class PreparePhase { reading_image, building_mesh, computing_coordinates, done };

/// How prepare works.
struct PrepareOptions {
  /// Threads prepare and the shot's renders may use: 0 = all cores. Results do not depend on it.
  int threads = 0;
  /// Bytes the shot may use (source, mesh, coordinate table, frames in flight); 0 = the
  /// default (a share of the machine's memory). A scene whose estimate exceeds it throws
  /// SceneError on the responsible field before the memory is allocated.
  std::uint64_t memory_limit = 0;
  /// A folder for the coordinate cache (docs/farm.md), shared by processes rendering the same
  /// scene; empty = no cache.
  std::filesystem::path cache_dir;
  /// Called as each phase starts, on the calling thread.
  std::function<void(PreparePhase)> on_phase;
  /// Called on the calling thread as each step of the phases starts, with its name, for
  /// progress display (the names may change between versions): "reading image", "mip pyramid",
  /// "coordinate cache load", "mesh: size field", "mesh: seeds", "mesh: triangulation",
  /// "mesh: refinement round N", "mesh: numbering", "coordinates" (or "harmonic ordering",
  /// "harmonic factorization" and "harmonic solve"), "coordinate cache store".
  std::function<void(std::string_view step)> on_step;
  /// Set from any thread to stop: polled between the phases and within each, every few
  /// milliseconds of work; prepare then throws Cancelled, having removed its temp files (a
  /// cache entry being written never appears under its name). Two library calls cannot be
  /// interrupted and run to their end first: CGAL's insertion of the mesh's seeds into its
  /// triangulation (about a second for a mesh of a million vertices) and Eigen's numeric
  /// factorization of a harmonic scene (seconds for a mesh of half a million; docs/performance.md,
  /// "Signals"). The `morphox` program ends itself a second after a signal in either.
  const std::atomic<bool>* cancel = nullptr;
};

/// The output window: `width` × `height` pixels. A single-image scene: source pixel (x, y)
/// lands on output pixel (x, y) + `offset` (canvas.offset, or what `size: fit` chose). A shot of
/// layers: output pixel (0, 0) is canvas pixel `origin` ([0, 0] unless the canvas is fitted).
struct Canvas {
  int width = 0;
  int height = 0;
  Vec2 offset{0.0, 0.0};
  /// Where the window lies on the scene's canvas: the canvas point output pixel (0, 0) shows
  /// (whole pixels; [0, 0] for a canvas of a given size). With `size: fit` the window is what
  /// fit chose, and its origin is written as the EXR data window's offset.
  Vec2 origin{0.0, 0.0};
};

/// One data plane of a frame, laid out as its EXR channels (docs/passes.md).
struct PassPlane {
  std::string layer;                  ///< "st", "coverage" or "forward"
  std::vector<std::string> channels;  ///< {"s", "t"}, {"A"}, {"u", "v"}
  /// width × height × channels.size() floats, pixel-interleaved, row-major, top row first.
  std::vector<float> values;
};

/// A frame's data passes (forward mapping): st, coverage and motion, in that order.
struct FramePlanes {
  int width = 0;
  int height = 0;
  std::vector<PassPlane> planes;
  /// The plane of `layer`, or nullptr.
  const PassPlane* find(std::string_view layer) const {
    for (const PassPlane& p : planes) {
      if (p.layer == layer) return &p;
    }
    return nullptr;
  }
};

/// A scene prepared for rendering: the source image linearised, the rest mesh, the coordinate
/// table, the timeline. Immutable; copies share it. render and render_passes may be called
/// from several threads at once; each call parallelises internally too.
class MORPHOX_API Shot {
 public:
  /// The frames the scene renders by default (timeline.frames), in order.
  const std::vector<int>& frames() const;
  /// The output window.
  Canvas canvas() const;
  /// What preparing did (times, cache, mesh and table sizes).
  const PrepareReport& report() const;
  /// The scene it was prepared from.
  const Scene& scene() const;

  /// The frame's RGBA, as the scene's frames are written (motion blur included): linear,
  /// premultiplied float, canvas().width × canvas().height. Any frame number, also outside
  /// frames() (the timeline holds its first and last keys). `cancel` (set from any thread) is
  /// polled per band of rows: set, render throws Cancelled (errors.h). The same for the calls
  /// below.
  Image render(int frame, const std::atomic<bool>* cancel = nullptr) const;

  /// The frame's st, coverage and motion planes (docs/passes.md), of the pose at `frame`.
  /// Forward mapping only: throws std::logic_error for `mapping: inverse`. A shot of layers
  /// gives each layer's planes, named `<layer>.st`, `<layer>.coverage`, `<layer>.forward`.
  FramePlanes render_passes(int frame, const std::atomic<bool>* cancel = nullptr) const;

  /// The names of a shot's layers, in the scene's list order; empty for a single-image scene.
  std::vector<std::string> layers() const;

  /// Layer `name` of a shot alone at `frame` (as `render --layer`): after its opacity, on a
  /// transparent canvas of canvas()'s size, placed by its parents. Throws
  /// std::invalid_argument for a name the shot does not have (or a single-image scene).
  Image render_layer(int frame, const std::string& name,
                     const std::atomic<bool>* cancel = nullptr) const;

  struct Impl;
  /// For the library's own use.
  explicit Shot(std::shared_ptr<const Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Prepares `scene` (from load_scene, or built in code and checked with validate_scene):
/// reads and linearises the source, builds the rest mesh and the coordinates (or loads them from
/// the cache). Throws SceneError for problems located in the scene (an unreadable image, over
/// the memory limit), Cancelled, and std::runtime_error for other failures.
MORPHOX_API Shot prepare(const Scene& scene, const PrepareOptions& options = {});

/// The outputs of `frames` that already exist, in frame order.
MORPHOX_API std::vector<std::string> existing_outputs(const std::string& pattern,
                                                      const std::vector<int>& frames);

/// Renders `frames` of `shot` and writes each to frame_path(pattern, frame) in the scene's
/// output settings (depth, compression, passes), frames in parallel; byte-identical for any
/// thread count and frame order. Each frame is written to a temp name and renamed into place.
/// Throws ExistingOutputsError (options.existing = refuse, before anything is rendered),
/// ImageIoError and std::runtime_error (the first failing frame in frame order; frames already
/// renamed stay complete).
MORPHOX_API SequenceReport render_sequence(const Shot& shot, const std::vector<int>& frames,
                                           const std::string& pattern,
                                           const SequenceOptions& options = {});

}  // namespace morphox
