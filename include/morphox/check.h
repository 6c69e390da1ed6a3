#pragma once
/// Checking a scene before preparing it (`morphox check`): what prepare and render_sequence
/// would refuse before doing any work, the settings a render would use and the memory it
/// would take. Reads the image's header only (PNG, EXR; other formats' size through the image
/// module), builds nothing.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "morphox/diagnostic.h"
#include "morphox/errors.h"
#include "morphox/export.h"
#include "morphox/scene.h"
#include "morphox/settings.h"
#include "morphox/shot.h"

namespace morphox {

/// How check_scene checks.
struct CheckOptions {
  /// The budget the memory estimate is compared with, bytes; 0 = the default share of the
  /// machine's memory (as PrepareOptions::memory_limit).
  std::uint64_t memory_limit = 0;
};

/// The memory a render of the scene would take, estimated as prepare estimates it before
/// building anything (one frame in flight per thread): the figures prepare compares with its
/// limit. The mesh is not built, so its size is the estimate's.
struct MemoryForecast {
  std::size_t mesh_vertices = 0;   ///< the rest mesh (0 for `mapping: inverse`, which has none)
  std::size_t mesh_triangles = 0;  ///< ≈ 2 per vertex
  std::uint64_t source_bytes = 0;  ///< the linear float source (and its mip pyramid)
  std::uint64_t frame_bytes = 0;   ///< the canvases of the frames in flight
  std::uint64_t mesh_bytes = 0;    ///< the mesh, and what building it holds at its peak
  std::uint64_t table_bytes = 0;   ///< the coordinate table (and the harmonic solver)
  /// The table holds the maps of a basis of the key poses rather than every coordinate
  /// (docs/math.md §4.8); basis_directions is that basis's size (0 for a coordinate table).
  bool pose_basis_table = false;
  std::size_t basis_directions = 0;
  std::uint64_t limit_bytes = 0;  ///< CheckOptions::memory_limit, or the default
  std::uint64_t total_bytes() const {
    return source_bytes + frame_bytes + mesh_bytes + table_bytes;
  }
  /// Whether prepare would accept it (its mesh may still outgrow the limit while refining).
  bool fits() const { return total_bytes() <= limit_bytes; }
};

/// What check_scene found: the scene is renderable as far as can be told without reading
/// pixels.
struct CheckReport {
  int image_width = 0;   ///< the source image's size, pixels
  int image_height = 0;  ///< the source image's size, pixels
  Canvas canvas;         ///< the output window (canvas.size, else the image's size)
  /// How frames are written to output.path: its depth, and its compression (output.compression
  /// or the format's default; unset for a format without the setting, or no output.path).
  OutputDepth depth = OutputDepth::uint8;
  std::optional<Compression> compression;
  MemoryForecast memory;
  /// When !memory.fits(): prepare's refusal, on the field responsible (canvas.size, image,
  /// coordinates.mesh.spacing or cage) with what the render would need.
  std::optional<Diagnostic> memory_problem;
};

/// Checks `scene` (from load_scene, its cage resolved) in the order a render meets the
/// problems, and throws SceneError for the first one, located at its field: output.path (when
/// set) cannot take the scene's frames (output_problem); the image cannot be read or is larger
/// than morphox reads; image_colorspace is unknown. Then estimates the render's memory; being
/// over CheckOptions::memory_limit is reported (memory_problem), not thrown. Throws
/// ImageModuleError when the image's size (a format other than PNG and EXR) or image_colorspace
/// (an OpenColorIO name) needs the image module and it cannot be loaded. No pixel is read and
/// nothing is built: it answers in milliseconds — except for `canvas: {size: fit}`, whose window
/// is found by preparing the scene (prepare), as long as a render's preparation takes. A scene
/// with layers is checked for its output path (each layer's image when it is prepared), and the
/// report holds the canvas (given, or fitted), the output's depth and compression, no image
/// size and no memory figures.
MORPHOX_API CheckReport check_scene(const Scene& scene, const CheckOptions& options = {});

/// Why `frame_count` frames, the first numbered `first_frame`, cannot be written to `pattern`
/// (`#` runs or `%04d`, frame_path): not a .png, .exr, .tif or .jpg path; several frames but no
/// frame number placeholder; a folder that cannot be created or written into. Empty when they
/// can. Creates nothing. The text follows the pattern in a message ("'out/f.png' has no frame
/// number placeholder (# or %04d), but 48 frames are rendered").
MORPHOX_API std::string output_problem(const std::string& pattern, std::size_t frame_count,
                                       int first_frame);

}  // namespace morphox
