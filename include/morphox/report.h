#pragma once
/// What preparing a shot did: times, the coordinate cache, the sizes of what was built.

#include <cstddef>
#include <cstdint>
#include <string>

#include "morphox/export.h"

namespace morphox {

/// What a lookup found.
enum class CacheLookup {
  hit,       ///< a valid entry; mesh and table were loaded from it
  missing,   ///< no entry for this key
  mismatch,  ///< an entry with this name whose format or key inputs differ
  corrupt,   ///< an entry that is truncated or fails its checksum
};

/// Wall seconds of the phases of prepare that it ran (0 for those it did not).
struct PrepareTimes {
  /// Tracing the rest cage of a `cage: {trace: …}` scene (reading the image's alpha, the
  /// traced-cage cache, the trace), which load_scene did (CageTrace::seconds): counted here
  /// and in PrepareReport::seconds, since it is part of what preparing the scene cost.
  double trace = 0.0;
  double read = 0.0;         ///< reading and linearising the source image
  double mesh = 0.0;         ///< build_rest_mesh
  double coordinates = 0.0;  ///< build_coordinates
  double cache_load = 0.0;   ///< looking up and reading the coordinate cache entry
  double cache_store = 0.0;  ///< writing the coordinate cache entry
  double total() const { return trace + read + mesh + coordinates + cache_load + cache_store; }
};

/// What preparing the scene did.
struct PrepareReport {
  /// Wall time of the whole preparation, and of the cage's trace when load_scene traced it.
  double seconds = 0.0;
  /// Its phases (image read, mesh, coordinates, cache); the rest of `seconds` is other_seconds.
  PrepareTimes times;
  bool cache_used = false;  ///< PrepareOptions::cache_dir was given
  CacheLookup cache_lookup = CacheLookup::missing;
  bool cache_stored = false;
  std::string cache_store_error;  ///< why the entry was not written (best effort)
  /// The mesh and table built or loaded, and the memory estimate checked before (bytes).
  std::size_t mesh_vertices = 0;
  std::size_t mesh_triangles = 0;
  std::size_t table_bytes = 0;
  /// Directions of the table's pose basis; 0 for a coordinate table (coordinate_table.h).
  std::size_t basis_directions = 0;
  bool pose_basis_table = false;
  std::uint64_t estimated_bytes = 0;
  std::uint64_t memory_limit = 0;
  /// `seconds` outside the timed phases (settings, timeline, mip pyramid, silhouette edges).
  double other_seconds() const { return seconds > times.total() ? seconds - times.total() : 0.0; }
};

/// "hit", "missing", "mismatch" or "corrupt".
MORPHOX_API const char* cache_lookup_name(CacheLookup lookup);

/// A byte count as the library's messages write it (a memory estimate and limit): "1.23 GB"
/// (10⁹ bytes, two decimals) from a gigabyte up, else whole megabytes rounded up, "456 MB".
MORPHOX_API std::string format_bytes(std::uint64_t bytes);

}  // namespace morphox
