#pragma once
/// An on-disk cache of the rest mesh and coordinate table, so that the chunks of a farm render
/// (or a rerun) skip the precompute. One file per key in a cache folder; the key is a hash of
/// everything that determines the mesh and table: the rest cage, the mesh options (spacing,
/// tolerances, domain, the poses it is refined for), the coordinate options (method, Green open
/// edges, pose basis), and the program version.
///
/// A file is trusted only if its magic, format version, key inputs (stored in full, compared
/// byte for byte, not just their hash) and payload checksum all match; anything else is
/// ignored and rebuilt. Files are written to a temp name in the folder and renamed into place,
/// so concurrent writers on many nodes never expose a partial file.

#include <atomic>
#include <cstdint>
#include <string>

#include <span>
#include <string_view>
#include <vector>

#include "morphox/report.h"
#include "morphox/settings.h"
#include "morphox/vec2.h"
#include "renderer/deform/build_coordinates.h"
#include "renderer/deform/coordinate_table.h"
#include "renderer/mesh/rest_mesh.h"

namespace morphox {

// cache_lookup_name is declared in morphox/report.h.

/// A cache folder and, after prepare_scene used it, what happened.
struct CoordinateCache {
  std::string dir;                            ///< created on first store
  CacheLookup lookup = CacheLookup::missing;  ///< set by load_cached_coordinates
  bool stored = false;                        ///< a new entry was written
  std::string store_error;                    ///< why storing failed (a cache is best effort)
};

/// Everything that determines a forward render's mesh and table, exactly as prepare_scene hands
/// it to build_rest_mesh and build_coordinates (the views must outlive the call they are
/// passed to).
struct CoordinateCacheKey {
  std::span<const Vec2> rest_cage;  ///< user order
  /// The mesh's options, but for those that are functions of the rest ones (the coordinates
  /// and pose maps: of the rest cage, the method and `poses`) and the vertex budget (which only
  /// stops a build).
  const MeshOptions* mesh = nullptr;
  /// Method, Green open edges and the table's pose basis.
  const CoordinateOptions* coordinates = nullptr;
};

/// The entry's file name for this key: `coords-<16 hex digits>.mxc`.
std::string coordinate_cache_file_name(const CoordinateCacheKey& key);

/// Loads mesh and table if `cache.dir` holds a valid entry; sets cache.lookup. Never throws
/// for a bad entry (it is reported as mismatch or corrupt and the caller rebuilds). Throws
/// Cancelled once `cancel` (core/cancel.h) is set, polled every few megabytes read or checked.
bool load_cached_coordinates(CoordinateCache& cache, const CoordinateCacheKey& key, RestMesh& mesh,
                             CoordinateTable& table, const std::atomic<bool>* cancel = nullptr);

/// What load_cached_coordinates makes of an entry file's bytes for `key`: hit (mesh and table
/// set), mismatch or corrupt (both left alone). It reads the file and calls this; the fuzz
/// target tools/fuzz/fuzz_coordinate_cache.cpp gives it bytes.
CacheLookup read_coordinate_cache_entry(std::string_view file_bytes, const CoordinateCacheKey& key,
                                        RestMesh& mesh, CoordinateTable& table,
                                        const std::atomic<bool>* cancel = nullptr);

/// Writes the entry atomically (temp file + rename). Failures are recorded in
/// cache.store_error, not thrown: a render never fails because its cache could not be written.
/// Once `cancel` is set it throws Cancelled, the temp file removed: the folder then holds the
/// entries it held before, each whole.
void store_cached_coordinates(CoordinateCache& cache, const CoordinateCacheKey& key,
                              const RestMesh& mesh, const CoordinateTable& table,
                              const std::atomic<bool>* cancel = nullptr);

}  // namespace morphox
